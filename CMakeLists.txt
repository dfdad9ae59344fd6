cmake_minimum_required(VERSION 3.25)
project(shadecheck VERSION 0.1.0 DESCRIPTION "Physically-verified shading test suite and benchmark harness"
        LANGUAGES C CXX)

option(SHADECHECK_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SHADECHECK_BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)
option(SHADECHECK_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)
set(SHADECHECK_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(SHADECHECK_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only: the fuzz preset)" OFF)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

include(ShadecheckDependencies)
include(ShadecheckOptions)

if(SHADECHECK_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

add_subdirectory(io)
add_subdirectory(models)
add_subdirectory(measured)
add_subdirectory(shaders)
add_subdirectory(validators)
add_subdirectory(report)
add_subdirectory(plugin)
add_subdirectory(conformance)
add_subdirectory(render)
add_subdirectory(tools)
add_subdirectory(runner)
add_subdirectory(cli)
add_subdirectory(tests)
if(SHADECHECK_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(SHADECHECK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(ShadecheckInstall)
include(shadecheckConformance)

# The out-of-tree example project, built against the installed package: its correct BRDFs pass
# and its subtly broken ones are rejected (examples/conformance). In a sanitizer build the
# installed static libraries are instrumented, so the example is built with the same sanitizers.
if(SHADECHECK_BUILD_TESTS)
  add_test(NAME examples.conformance_project
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DWORK_DIR=${PROJECT_BINARY_DIR}/example-test "-DSANITIZE=${SHADECHECK_SANITIZE}"
            -P ${PROJECT_SOURCE_DIR}/examples/run_example_test.cmake)
  set_tests_properties(examples.conformance_project PROPERTIES LABELS quick TIMEOUT 900)

  # The release preset, which scripts/run-main builds, generates: it builds benchmarks without
  # tests, so a benchmark that needs a test-only target fails there and nowhere else.
  add_test(NAME robust.Presets.ReleaseConfigures
    COMMAND ${CMAKE_COMMAND} --fresh --preset release -B ${PROJECT_BINARY_DIR}/preset-test/release
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(robust.Presets.ReleaseConfigures PROPERTIES LABELS quick TIMEOUT 300)
endif()
