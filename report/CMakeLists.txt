# Report writers: JSON (versioned schema), JUnit XML, Markdown, HTML.
find_package(nlohmann_json CONFIG REQUIRED)

execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE SHADECHECK_COMMIT
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR NOT SHADECHECK_COMMIT)
  set(SHADECHECK_COMMIT unknown)
else()
  # Re-configure when HEAD moves, so a report never names the commit of an earlier build (the
  # shard merge refuses shards of different commits).
  execute_process(COMMAND git rev-parse --path-format=absolute --git-path HEAD
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE git_head_file OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  execute_process(COMMAND git symbolic-ref -q HEAD
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE git_branch_ref OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  set(git_watched ${git_head_file})
  if(git_branch_ref)
    execute_process(COMMAND git rev-parse --path-format=absolute --git-path ${git_branch_ref}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE git_ref_file OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(EXISTS "${git_ref_file}")
      list(APPEND git_watched ${git_ref_file})
    endif()
  endif()
  foreach(file IN LISTS git_watched)
    if(EXISTS "${file}")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
    endif()
  endforeach()
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set(SHADECHECK_REPORTED_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}} -fno-fast-math -ffp-contract=off")
string(STRIP "${SHADECHECK_REPORTED_FLAGS}" SHADECHECK_REPORTED_FLAGS)
configure_file(build_info_config.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/report/build_info_config.h @ONLY)

add_library(shadecheck_report STATIC
  build_info.cpp
  html_report.cpp
  json_report.cpp
  junit_report.cpp
  lobes.cpp
  markdown_report.cpp
  report.cpp
  trade_document.cpp)
add_library(shadecheck::report ALIAS shadecheck_report)
target_include_directories(shadecheck_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(shadecheck_report PUBLIC shadecheck::validators shadecheck::io shadecheck::reference_values
  PRIVATE nlohmann_json::nlohmann_json)

# The reference-values file (pinned values of a production shader) on its own, because it is
# installed: the conformance library reads it for shadecheck_add_conformance(... REFERENCE_VALUES).
add_library(shadecheck_reference_values STATIC reference_values_file.cpp)
add_library(shadecheck::reference_values ALIAS shadecheck_reference_values)
target_link_libraries(shadecheck_reference_values PUBLIC shadecheck::validators
  PRIVATE shadecheck::io nlohmann_json::nlohmann_json)

# The HTML report's page and the charting libraries it copies (installed from npm by
# scripts/install-deps into report/web/node_modules), staged in the build tree.
set(report_assets ${PROJECT_BINARY_DIR}/share/shadecheck/report)
set(vendor_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/web/node_modules/vega/build/vega.min.js
  ${CMAKE_CURRENT_SOURCE_DIR}/web/node_modules/vega-lite/build/vega-lite.min.js
  ${CMAKE_CURRENT_SOURCE_DIR}/web/node_modules/vega-embed/build/vega-embed.min.js)
foreach(file IN LISTS vendor_sources)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "shadecheck: ${file} is missing; run scripts/install-deps (it installs the report's "
                        "charting libraries from npm)")
  endif()
endforeach()
set(page_sources ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${CMAKE_CURRENT_SOURCE_DIR}/web/app.js
  ${CMAKE_CURRENT_SOURCE_DIR}/web/style.css)
add_custom_command(OUTPUT ${report_assets}/stamp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${report_assets}/vendor
  COMMAND ${CMAKE_COMMAND} -E copy ${vendor_sources} ${report_assets}/vendor/
  COMMAND ${CMAKE_COMMAND} -E copy ${page_sources} ${report_assets}/
  COMMAND ${CMAKE_COMMAND} -E touch ${report_assets}/stamp
  DEPENDS ${vendor_sources} ${page_sources}
  COMMENT "Staging the HTML report assets")
add_custom_target(shadecheck_report_assets DEPENDS ${report_assets}/stamp)
add_dependencies(shadecheck_report shadecheck_report_assets)
target_compile_definitions(shadecheck_report PRIVATE SHADECHECK_BUILD_ASSETS_DIR="${report_assets}")

if(SHADECHECK_BUILD_TESTS)
  shadecheck_add_gtest(report_test AREA report
    SOURCES html_report_test.cpp json_report_test.cpp junit_report_test.cpp
      markdown_report_test.cpp
    LIBRARIES shadecheck::report)
  target_compile_definitions(report_test PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
