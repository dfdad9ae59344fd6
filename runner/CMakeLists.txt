# The jobs behind the shadecheck command, one entry point each (validate a request, compare scenes,
# the main job, merge shards, run the benchmarks, list the models): case selection and sharding,
# plugin and differential workers, the report outputs. cli/ parses arguments and calls these.
add_library(shadecheck_runner STATIC bench.cpp crash_result.cpp differential.cpp install_layout.cpp isolated_validators.cpp list.cpp main_job.cpp
  merge.cpp outputs.cpp plugin_runner.cpp run_cases.cpp scene_compare.cpp scene_jobs.cpp shader_runner.cpp shard.cpp
  simd_handle.cpp validate.cpp)
add_library(shadecheck::runner ALIAS shadecheck_runner)
target_link_libraries(shadecheck_runner PUBLIC shadecheck::models shadecheck::validators shadecheck::report
  shadecheck::plugin shadecheck::measured shadecheck::shaders shadecheck::io TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE shadecheck::batch xsimd shadecheck::options)
target_compile_definitions(shadecheck_runner PRIVATE
  SHADECHECK_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/references"
  SHADECHECK_SCENE_TOOL="$<TARGET_FILE:shadecheck_scene>"
  SHADECHECK_BENCH_DIR="${PROJECT_BINARY_DIR}/bench")

if(SHADECHECK_BUILD_TESTS)
  # A built-in model's float32 batches on each ISA's SIMD kernel equal its scalar evaluation.
  shadecheck_add_gtest(runner_test AREA runner SOURCES simd_handle_test.cpp LIBRARIES shadecheck::runner shadecheck::batch)
endif()
