# `cmake --install` gives a CMake package: headers, static libraries, the shadecheck command and
# scene tool, the reference scenes, the report assets, and shadecheckConfig.cmake with shadecheck_add_conformance.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(shadecheck_models PROPERTIES EXPORT_NAME models)
set_target_properties(shadecheck_validators PROPERTIES EXPORT_NAME validators)
set_target_properties(shadecheck_conformance PROPERTIES EXPORT_NAME conformance)
set_target_properties(shadecheck_options PROPERTIES EXPORT_NAME options)
set_target_properties(shadecheck_plugin_abi PROPERTIES EXPORT_NAME plugin_abi)
# The reference-values reader (and the atomic writer it links) for the conformance library's
# REFERENCE_VALUES; the rest of report/ stays uninstalled.
set_target_properties(shadecheck_reference_values PROPERTIES EXPORT_NAME reference_values)
set_target_properties(shadecheck_io PROPERTIES EXPORT_NAME io)
install(TARGETS shadecheck_options shadecheck_models shadecheck_validators shadecheck_conformance
                shadecheck_plugin_abi shadecheck shadecheck_reference_values shadecheck_io
  EXPORT shadecheckTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir IN ITEMS models validators conformance)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shadecheck/${dir}
    FILES_MATCHING PATTERN "*.h" PATTERN "*_test.h" EXCLUDE PATTERN "test_support.h" EXCLUDE)
endforeach()
# The scene tool and the reference scenes, so an installed `shadecheck` runs the whole main job.
install(TARGETS shadecheck_scene RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/references/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shadecheck/references)
install(FILES ${PROJECT_SOURCE_DIR}/plugin/include/shadecheck/plugin.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shadecheck)
install(FILES ${PROJECT_SOURCE_DIR}/report/reference_values_file.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shadecheck/report)
install(DIRECTORY ${PROJECT_BINARY_DIR}/share/shadecheck/report/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shadecheck/report
  PATTERN stamp EXCLUDE)
install(EXPORT shadecheckTargets NAMESPACE shadecheck:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shadecheck)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/shadecheckConfig.cmake.in
  ${PROJECT_BINARY_DIR}/shadecheckConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shadecheck)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/shadecheckConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/shadecheckConfig.cmake ${PROJECT_BINARY_DIR}/shadecheckConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/shadecheckConformance.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shadecheck)
