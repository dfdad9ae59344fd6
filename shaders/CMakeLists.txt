# Shading code as it ships: BRDF Explorer files and GLSL, compiled with glslang and evaluated with
# Vulkan (lavapipe on the CPU by default; scripts/install-deps installs both).
find_package(Vulkan REQUIRED)
# glslang directly, through its own CMake package (glslang::SPIRV brings glslang and SPIRV-Tools):
# Debian 12's libshaderc.so leaves glslang's symbols undefined, and linking them in beside it
# crashes in GlslangToSpv.
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)

add_library(shadecheck_shaders STATIC
  shader_source.cpp
  builtin_names.cpp
  brdf_explorer_file.cpp
  shader_file.cpp
  glsl_program.cpp
  vulkan_evaluator.cpp
  shader_model.cpp)
add_library(shadecheck::shaders ALIAS shadecheck_shaders)
# Debian's glslang is built without RTTI: UBSan's vptr check (the asan preset) would need its
# typeinfo, so this one file goes without that check.
set_source_files_properties(glsl_program.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
target_link_libraries(shadecheck_shaders
  PUBLIC shadecheck::models shadecheck::options
  PRIVATE shadecheck::io Vulkan::Vulkan glslang::SPIRV glslang::glslang glslang::glslang-default-resource-limits)

if(SHADECHECK_BUILD_TESTS)
  shadecheck_add_gtest(shaders_test AREA shaders
    SOURCES brdf_explorer_file_test.cpp builtin_names_test.cpp shader_file_test.cpp shader_model_test.cpp
    LIBRARIES shadecheck::shaders shadecheck::validators)
  shadecheck_add_gtest(shaders_suite_test AREA shaders TIER full
    SOURCES shader_suite_full_test.cpp
    LIBRARIES shadecheck::shaders shadecheck::validators)
  foreach(test IN ITEMS shaders_test shaders_suite_test)
    target_compile_definitions(${test} PRIVATE SHADER_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/brdf-explorer"
      GLSL_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/glsl" HLSL_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/hlsl")
  endforeach()
endif()
