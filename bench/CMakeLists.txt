# Google Benchmark suites, and in tool/ the mains of the trade runner and the timed tools. Speed is
# measured here, never asserted in a test.
add_executable(shadecheck_bench scalar_model_bench.cpp)
target_link_libraries(shadecheck_bench PRIVATE shadecheck::models benchmark::benchmark shadecheck::options)

# The batch benchmarks: every ISA's kernels in one binary (models/batch_eval.h), each ISA this CPU
# has timed, or SHADECHECK_ISA's alone.
add_executable(shadecheck_bench_batch batch_eval_bench.cpp)
target_link_libraries(shadecheck_bench_batch PRIVATE shadecheck::batch shadecheck::io xsimd benchmark::benchmark shadecheck::options)
# The documented maximum error of each ISA's batch evaluation against long double: tests
# bench.EveryIsa/BatchAccuracy.*, an ISA the CPU lacks skipped with its reason.
if(SHADECHECK_BUILD_TESTS)
  shadecheck_add_gtest(batch_accuracy_test AREA bench SOURCES batch_accuracy_test.cpp
    LIBRARIES shadecheck::batch xsimd)
endif()

# The validators' own cost: chi-square at 10^6 samples, the albedo and stability sweeps, the quick tier.
add_executable(shadecheck_bench_validators validator_bench.cpp)
target_link_libraries(shadecheck_bench_validators PRIVATE shadecheck::validators benchmark::benchmark TBB::tbb
  shadecheck::options)

# A GGX shader on lavapipe against the same GGX as a C plugin, a scalar built-in and a SIMD batch.
add_executable(shadecheck_bench_shader shader_bench.cpp)
target_link_libraries(shadecheck_bench_shader PRIVATE shadecheck::shaders shadecheck::plugin shadecheck::batch xsimd
  benchmark::benchmark shadecheck::options)
target_compile_definitions(shadecheck_bench_shader PRIVATE
  SHADECHECK_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/brdf-explorer"
  SHADECHECK_GLSL_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/glsl" SHADECHECK_PLUGIN_DIR="${PROJECT_BINARY_DIR}/plugin")
add_dependencies(shadecheck_bench_shader ggx_plugin_float32)

# Measured-BRDF representations: time per evaluation of tables and SH against the analytic source.
add_executable(shadecheck_bench_measured measured_bench.cpp)
target_link_libraries(shadecheck_bench_measured PRIVATE shadecheck::measured benchmark::benchmark shadecheck::options)

# The speed/accuracy trade runner (bench/trade.h): every axis where accuracy is bought with time,
# error and time side by side, and the Pareto front, as a table and as JSON. The SIMD axis runs
# the batch kernels of every ISA this CPU has (models/batch_eval.h).
add_library(shadecheck_trade_core STATIC pareto.cpp trade_json.cpp trade_runner.cpp trade_eval.cpp trade_brdf_axes.cpp
  trade_render_axes.cpp trade_monte_carlo_axes.cpp trade_measured_axes.cpp)
target_link_libraries(shadecheck_trade_core PUBLIC shadecheck::models shadecheck::options
  PRIVATE shadecheck::batch shadecheck::render shadecheck::validators shadecheck::measured TBB::tbb nlohmann_json::nlohmann_json)
add_executable(shadecheck_trade tool/trade_main.cpp)
target_link_libraries(shadecheck_trade PRIVATE shadecheck_trade_core shadecheck::report shadecheck::options)
target_compile_definitions(shadecheck_trade PRIVATE SHADECHECK_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/references")

if(SHADECHECK_BUILD_TESTS)
  shadecheck_add_gtest(trade_test AREA bench SOURCES trade_test.cpp bench_command_test.cpp
    LIBRARIES shadecheck_trade_core shadecheck::report nlohmann_json::nlohmann_json)
  add_dependencies(trade_test shadecheck shadecheck_trade)
  target_compile_definitions(trade_test PRIVATE SHADECHECK_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/references"
    SHADECHECK_EXE="$<TARGET_FILE:shadecheck>" TRADE_DIR="$<TARGET_FILE_DIR:shadecheck_trade>")
endif()

# The renderer against POV-Ray on the reference scenes (same size and threads, interleaved, medians,
# ratios, the image checked): a plain timed tool writing JSON, since it times whole processes.
add_library(shadecheck_bench_timing STATIC power_law_fit.cpp povray_statistics.cpp)
target_link_libraries(shadecheck_bench_timing PUBLIC shadecheck::options)
add_library(shadecheck_bench_threads STATIC tool/ready_threads.cpp)
target_link_libraries(shadecheck_bench_threads PUBLIC TBB::tbb shadecheck::options)
add_executable(shadecheck_bench_render tool/render_bench.cpp tool/trace_limit.cpp)
target_link_libraries(shadecheck_bench_render PRIVATE shadecheck_bench_timing shadecheck_bench_threads
  shadecheck::render_io embree TBB::tbb nlohmann_json::nlohmann_json shadecheck::options)
target_compile_definitions(shadecheck_bench_render PRIVATE SHADECHECK_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/references")

# How cost grows with the work (pixels, triangles, lights, BRDF evaluations, samples), with the
# fitted exponent of each.
add_executable(shadecheck_bench_scaling tool/scaling_bench.cpp)
target_link_libraries(shadecheck_bench_scaling PRIVATE shadecheck_bench_timing shadecheck::render embree TBB::tbb
  nlohmann_json::nlohmann_json shadecheck::options)
target_compile_definitions(shadecheck_bench_scaling PRIVATE SHADECHECK_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/references")

target_link_libraries(shadecheck_bench_timing PUBLIC shadecheck::models)

if(SHADECHECK_BUILD_TESTS)
  shadecheck_add_gtest(bench_timing_test AREA bench SOURCES median_test.cpp power_law_fit_test.cpp povray_statistics_test.cpp
    tool/ready_threads_test.cpp LIBRARIES shadecheck_bench_timing shadecheck_bench_threads)
  # Both timed tools refuse an unknown --isa as bad usage (exit 2) naming the option and the value,
  # before any work.
  foreach(tool shadecheck_bench_render shadecheck_bench_scaling)
    add_test(NAME bench.Tools.${tool}RefusesAnUnknownIsa
      COMMAND sh -c "\"$1\" --isa avx3 2>&1; echo \"exit $?\"" sh $<TARGET_FILE:${tool}>)
    set_tests_properties(bench.Tools.${tool}RefusesAnUnknownIsa PROPERTIES LABELS quick
      PASS_REGULAR_EXPRESSION "--isa = 'avx3': not an instruction set[^\n]*\nexit 2")
  endforeach()
  # The trace-limit measurement traces one primary ray per pixel (32 × 24) and shadow rays from
  # the lit hits.
  add_test(NAME bench.Tools.shadecheck_bench_renderTracesOnePrimaryRayPerPixelAlone
    COMMAND $<TARGET_FILE:shadecheck_bench_render> ${PROJECT_SOURCE_DIR}/references/01_diffuse_sphere --ours-only
      --size 32 24 --threads 1 --repetitions 1)
  set_tests_properties(bench.Tools.shadecheck_bench_renderTracesOnePrimaryRayPerPixelAlone PROPERTIES LABELS quick
    PASS_REGULAR_EXPRESSION "\"primary_rays\": 768,\n *\"shadow_rays\": [1-9][0-9]*,")
endif()

# No baseline code calls into code built for a wider ISA (tests/isa_leak_check.py): checked in the
# disassembly of the executables that hold the batch kernels, and of the two that run the
# renderer's (the scene tool and the render benchmark), so on any machine.
if(SHADECHECK_BUILD_TESTS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME bench.IsaLeakCheck.NoBaselineCodeCallsWiderIsaCode
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/isa_leak_check.py
      $<TARGET_FILE:shadecheck_bench_batch> $<TARGET_FILE:batch_accuracy_test> $<TARGET_FILE:shadecheck_trade>
      $<TARGET_FILE:models_simd_test> $<TARGET_FILE:shadecheck_scene> $<TARGET_FILE:shadecheck_bench_render>)
  set_tests_properties(bench.IsaLeakCheck.NoBaselineCodeCallsWiderIsaCode PROPERTIES LABELS quick)
endif()
