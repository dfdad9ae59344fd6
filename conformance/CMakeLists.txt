# The library behind shadecheck_add_conformance: GoogleTest cases over a user's models, and the
# differential check against a declared reference (a built-in model or a reference-values file).
add_library(shadecheck_conformance STATIC conformance_main.cpp)
add_library(shadecheck::conformance ALIAS shadecheck_conformance)
target_link_libraries(shadecheck_conformance PUBLIC shadecheck::validators shadecheck::reference_values GTest::gtest
  GTest::gtest_main)

if(SHADECHECK_BUILD_TESTS)
  # shadecheck_add_conformance's misuse messages (REFERENCE naming nothing, MAP without REFERENCE, ...).
  add_test(NAME conformance.cmake_misuse
    COMMAND ${CMAKE_COMMAND} -DMODULE=${PROJECT_SOURCE_DIR}/cmake/shadecheckConformance.cmake
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake-misuse -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake_misuse_test.cmake)
  set_tests_properties(conformance.cmake_misuse PROPERTIES LABELS quick)
endif()
