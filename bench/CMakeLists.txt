# Google Benchmark suites. Speed is measured here, never asserted in a test.
add_executable(shadecheck_bench scalar_model_bench.cpp)
target_link_libraries(shadecheck_bench PRIVATE shadecheck::models benchmark::benchmark shadecheck::options)

# The batch benchmarks, built once per instruction set: every translation unit of such a binary
# is compiled for that ISA, so no scalar code compiled for a wider ISA leaks into a narrower one.
# GCC 12 reports false positives from inside avx512fintrin.h (_mm512_undefined_*) and xsimd's
# scalar-pointer constructor under inlining; they are silenced for these targets only.
file(READ /proc/cpuinfo shadecheck_cpuinfo)
set(isa_cpu_flag_avx2 avx2)
set(isa_cpu_flag_avx512 avx512f)
foreach(isa IN ITEMS avx2 avx512)
  if(isa STREQUAL "avx2")
    set(arch_flags -march=x86-64-v3)
  else()
    set(arch_flags -march=x86-64-v4 -mprefer-vector-width=512)
  endif()
  add_executable(shadecheck_bench_batch_${isa} batch_eval_bench.cpp)
  target_compile_options(shadecheck_bench_batch_${isa} PRIVATE ${arch_flags}
    -Wno-uninitialized -Wno-maybe-uninitialized -Wno-array-bounds)
  target_link_libraries(shadecheck_bench_batch_${isa} PRIVATE shadecheck::models xsimd benchmark::benchmark
    shadecheck::options)
  # The documented maximum error of each batch evaluation against long double, for each ISA the
  # build machine can run: tests bench.<isa>.BatchAccuracy.*.
  if(SHADECHECK_BUILD_TESTS AND shadecheck_cpuinfo MATCHES " ${isa_cpu_flag_${isa}} ")
    shadecheck_add_gtest(batch_accuracy_test_${isa} AREA bench.${isa} SOURCES batch_accuracy_test.cpp
      LIBRARIES shadecheck::models xsimd)
    target_compile_options(batch_accuracy_test_${isa} PRIVATE ${arch_flags}
      -Wno-uninitialized -Wno-maybe-uninitialized -Wno-array-bounds)
  endif()
endforeach()

# The validators' own cost: chi-square at 10^6 samples, the albedo and stability sweeps, the quick tier.
add_executable(shadecheck_bench_validators validator_bench.cpp)
target_link_libraries(shadecheck_bench_validators PRIVATE shadecheck::validators benchmark::benchmark TBB::tbb
  shadecheck::options)

# Measured-BRDF representations: time per evaluation of tables and SH against the analytic source.
add_executable(shadecheck_bench_measured measured_bench.cpp)
target_link_libraries(shadecheck_bench_measured PRIVATE shadecheck::measured benchmark::benchmark shadecheck::options)

# The speed/accuracy trade runner (bench/trade.h): every axis where accuracy is bought with time,
# error and time side by side, and the Pareto front, as a table and as JSON. The SIMD axis's kernels
# are one source built once per instruction set into object libraries of their own; the runner,
# built for the baseline, calls the wider ones only on a CPU that has them.
set(trade_isa_flags_avx2 -march=x86-64-v3)
set(trade_isa_flags_avx512 -march=x86-64-v4 -mprefer-vector-width=512)
set(trade_simd_objects)
foreach(isa IN ITEMS avx2 avx512)
  add_library(shadecheck_trade_simd_${isa} OBJECT trade_simd_kernels.cpp)
  target_compile_options(shadecheck_trade_simd_${isa} PRIVATE ${trade_isa_flags_${isa}}
    -Wno-uninitialized -Wno-maybe-uninitialized -Wno-array-bounds)
  target_link_libraries(shadecheck_trade_simd_${isa} PRIVATE shadecheck::models xsimd shadecheck::options)
  list(APPEND trade_simd_objects $<TARGET_OBJECTS:shadecheck_trade_simd_${isa}>)
endforeach()
add_library(shadecheck_trade_core STATIC pareto.cpp trade_json.cpp trade_runner.cpp trade_eval.cpp trade_brdf_axes.cpp
  trade_render_axes.cpp trade_monte_carlo_axes.cpp trade_measured_axes.cpp ${trade_simd_objects})
target_link_libraries(shadecheck_trade_core PUBLIC shadecheck::models shadecheck::options
  PRIVATE shadecheck::render shadecheck::validators shadecheck::measured TBB::tbb nlohmann_json::nlohmann_json)
add_executable(shadecheck_trade trade_main.cpp)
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
add_executable(shadecheck_bench_render render_bench.cpp)
target_link_libraries(shadecheck_bench_render PRIVATE shadecheck_bench_timing shadecheck::render_io embree TBB::tbb
  nlohmann_json::nlohmann_json shadecheck::options)
target_compile_definitions(shadecheck_bench_render PRIVATE SHADECHECK_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/references")

# How cost grows with the work (pixels, triangles, lights, BRDF evaluations, samples), with the
# fitted exponent of each.
add_executable(shadecheck_bench_scaling scaling_bench.cpp)
target_link_libraries(shadecheck_bench_scaling PRIVATE shadecheck_bench_timing shadecheck::render embree TBB::tbb
  nlohmann_json::nlohmann_json shadecheck::options)
target_compile_definitions(shadecheck_bench_scaling PRIVATE SHADECHECK_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/references")

if(SHADECHECK_BUILD_TESTS)
  shadecheck_add_gtest(bench_timing_test AREA bench SOURCES power_law_fit_test.cpp povray_statistics_test.cpp
    LIBRARIES shadecheck_bench_timing)
endif()
