# The shadecheck command: argument parsing only; each subcommand calls its job in runner/.
find_package(CLI11 CONFIG REQUIRED)

add_executable(shadecheck main.cpp isa_option.cpp seed_option.cpp)
target_link_libraries(shadecheck PRIVATE shadecheck::runner CLI11::CLI11 TBB::tbb shadecheck::options)
# The main job compares the reference scenes through shadecheck_scene, a separate process
# (OpenImageIO costs every process that links it 0.7 s of start-up).
add_dependencies(shadecheck shadecheck_scene)

if(SHADECHECK_BUILD_TESTS)
  shadecheck_add_gtest(cli_test AREA cli SOURCES cli_test.cpp precision_cli_test.cpp LIBRARIES shadecheck::plugin
    shadecheck::report nlohmann_json::nlohmann_json)
  add_dependencies(cli_test shadecheck test_plugin_good test_plugin_v1 ggx_plugin_float32 ggx_plugin_float32_asymmetric
    float_plugin_correct float_plugin_missing_inv_pi float_plugin_negative_grazing float_plugin_pdf_09 float_plugin_anisotropic
    float_plugin_asymmetric half_plugin_correct half_plugin_missing_inv_pi half_plugin_negative_grazing half_plugin_pdf_09
    half_plugin_anisotropic half_plugin_asymmetric)
  shadecheck_add_gtest(differential_cli_test AREA cli SOURCES differential_cli_test.cpp
    LIBRARIES shadecheck::plugin shadecheck::reference_values)
  # The property runs of the wrong plugins, the MERL table and a whole-grid pin (seconds): full tier.
  shadecheck_add_gtest(differential_cli_full_test TIER full AREA cli SOURCES differential_cli_full_test.cpp
    LIBRARIES shadecheck::plugin shadecheck::measured shadecheck::reference_values)
  foreach(test IN ITEMS differential_cli_test differential_cli_full_test)
    add_dependencies(${test} shadecheck ggx_plugin_right ggx_plugin_unsquared ggx_plugin_schlick4)
    target_compile_definitions(${test} PRIVATE SHADECHECK_EXE="$<TARGET_FILE:shadecheck>"
      TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/plugin")
  endforeach()
  target_compile_definitions(cli_test PRIVATE SHADECHECK_EXE="$<TARGET_FILE:shadecheck>"
    TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/plugin")
  shadecheck_add_gtest(cli_commands_test AREA cli SOURCES selection_test.cpp scene_commands_test.cpp shader_cli_test.cpp
    LIBRARIES shadecheck::plugin shadecheck::report)
  add_dependencies(cli_commands_test shadecheck shadecheck_scene)
  target_compile_definitions(cli_commands_test PRIVATE SHADECHECK_EXE="$<TARGET_FILE:shadecheck>"
    SHADECHECK_SCENE_EXE="$<TARGET_FILE:shadecheck_scene>" SHADECHECK_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/references"
    SHADECHECK_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/brdf-explorer"
    SHADECHECK_GLSL_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/glsl"
    SHADECHECK_HLSL_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/hlsl")
endif()
