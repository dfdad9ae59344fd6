# Cross-cutting robustness tests: the bad-input corpus, and interrupted writes.
if(SHADECHECK_BUILD_TESTS)
  # tests/bad-inputs/cases.json: one CTest entry per reader or command, each running all its cases.
  shadecheck_add_gtest(bad_inputs_test AREA robust SOURCES bad_inputs_test.cpp
    LIBRARIES shadecheck::render shadecheck::measured shadecheck::plugin shadecheck::report nlohmann_json::nlohmann_json)
  add_dependencies(bad_inputs_test shadecheck shadecheck_scene test_plugin_good test_plugin_no_symbol
    test_plugin_wrong_abi test_plugin_duplicate_model test_plugin_duplicate_preset test_plugin_count_zero
    test_plugin_count_negative test_plugin_count_huge test_plugin_control_name test_plugin_bad_precision
    test_plugin_exit0 test_plugin_segfault test_plugin_abort test_plugin_stack_overflow test_plugin_hang
    test_plugin_hang_in_create test_plugin_allocates test_plugin_nan test_plugin_garbage test_plugin_printf
    test_plugin_forks)
  target_compile_definitions(bad_inputs_test PRIVATE
    BAD_INPUTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad-inputs"
    SHADECHECK_EXE="$<TARGET_FILE:shadecheck>"
    SHADECHECK_SCENE_EXE="$<TARGET_FILE:shadecheck_scene>"
    TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/plugin"
    BENCH_COMPARE_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/bench-compare")

  # SIGINT and SIGTERM in the middle of writing reports leave the previous ones intact.
  shadecheck_add_gtest(interrupted_write_test AREA robust SOURCES interrupted_write_test.cpp)
  add_dependencies(interrupted_write_test shadecheck)
  target_compile_definitions(interrupted_write_test PRIVATE SHADECHECK_EXE="$<TARGET_FILE:shadecheck>")

  # The POV-Ray exporter and the MERL writer replace files atomically.
  shadecheck_add_gtest(atomic_writers_test AREA robust SOURCES atomic_writers_test.cpp
    LIBRARIES shadecheck::render shadecheck::measured shadecheck::io)
  target_compile_definitions(atomic_writers_test PRIVATE SHADECHECK_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/references")

  # scripts/regenerate-references on a copy of one small scene: a whole run, and SIGINT or
  # SIGTERM mid-export or mid-render. Full tier: it needs povray, and each case starts the scene
  # tool (OpenImageIO, ~0.7 s) once or twice and POV-Ray once: 1-3 s a case on an idle machine.
  shadecheck_add_gtest(regenerate_interrupt_test TIER full AREA robust SOURCES regenerate_interrupt_test.cpp)
  add_dependencies(regenerate_interrupt_test shadecheck_scene)
  target_compile_definitions(regenerate_interrupt_test PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHADECHECK_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/references" PROJECT_BINARY_DIR="${PROJECT_BINARY_DIR}")

  # A plugin that crashes, aborts, hangs, overflows its stack, or returns NaN or garbage.
  shadecheck_add_gtest(plugin_faults_test AREA robust SOURCES plugin_faults_test.cpp
    LIBRARIES shadecheck::plugin shadecheck::report)
  add_dependencies(plugin_faults_test shadecheck test_plugin_segfault test_plugin_abort test_plugin_hang
    test_plugin_stack_overflow test_plugin_nan test_plugin_garbage test_plugin_good test_plugin_exit0 test_plugin_printf
    test_plugin_forks test_plugin_hang_in_create test_plugin_allocates)
  target_compile_definitions(plugin_faults_test PRIVATE SHADECHECK_EXE="$<TARGET_FILE:shadecheck>"
    TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/plugin")

  # The libFuzzer targets, a minute each, in their own clang build (build/fuzz, the fuzz preset):
  # full tier only. Not from a sanitizer build, whose full tier would fuzz a second time.
  if(NOT SHADECHECK_SANITIZE)
    add_test(NAME robust.fuzz COMMAND ${PROJECT_SOURCE_DIR}/fuzz/run-fuzzers 60)
    set_tests_properties(robust.fuzz PROPERTIES LABELS full TIMEOUT 3600 RUN_SERIAL TRUE)
  endif()
endif()
