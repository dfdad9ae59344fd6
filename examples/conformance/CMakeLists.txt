# An out-of-tree project that puts its own BRDFs through shadecheck's conformance gate, against
# the installed package:
#   cmake -S examples/conformance -B build/example -DCMAKE_PREFIX_PATH=<shadecheck prefix>
#   cmake --build build/example && ctest --test-dir build/example
# The correct BRDFs pass; the subtly broken ones are rejected with the worst case and the command
# that reproduces it. The GGX pair (3, 4) is valid but partly the wrong function: the property
# validators pass both, and the comparison with the declared reference model rejects the wrong one.
cmake_minimum_required(VERSION 3.25)
project(shadecheck_example LANGUAGES C CXX)

find_package(shadecheck 0.1 REQUIRED)
enable_testing()

# 1. C++ models through the whole validator suite (one CTest test per model × preset).
shadecheck_add_conformance(TARGET example_cpp_conformance SOURCES my_brdfs.cpp)

# 2. The same gate for a plugin through the C ABI, run in a child process.
add_library(my_plugin MODULE my_plugin.c)
target_link_libraries(my_plugin PRIVATE shadecheck::plugin_abi m)
shadecheck_add_conformance(TARGET example_plugin_conformance PLUGIN my_plugin
  MODELS example-lambert example-lambert-missing-pi)

# 3. C++ models declared against a built-in reference: every property validator, plus a
#    differential case per model (my-ggx passes it, my-ggx-unsquared does not).
shadecheck_add_conformance(TARGET example_cpp_differential SOURCES my_ggx.cpp
  REFERENCE cook-torrance-ggx-smith-correlated-schlick MAP "alpha=roughness^2")

# 4. The same declaration for a plugin (studio-ggx passes, studio-ggx-schlick4 does not).
add_library(my_ggx_plugin MODULE my_ggx_plugin.c)
target_link_libraries(my_ggx_plugin PRIVATE shadecheck::plugin_abi m)
shadecheck_add_conformance(TARGET example_plugin_differential PLUGIN my_ggx_plugin
  MODELS studio-ggx studio-ggx-schlick4
  REFERENCE cook-torrance-ggx-smith-correlated-schlick MAP "alpha=roughness^2" DIFF_EVAL_ONLY)

# 5. GLSL as it ships, on Vulkan (lavapipe on the CPU): every validator with the claims and
#    presets of each file's .json, and the comparison with the built-in GGX, which the GLSL GGX
#    passes (eval, pdf and sampling) and the one that forgot to square its roughness fails.
shadecheck_add_conformance(TARGET example_glsl GLSL ../glsl/ggx.glsl ../glsl/broken/ggx-unsquared.glsl
  REFERENCE cook-torrance-ggx-smith-correlated-schlick MAP "alpha=roughness^2")

# 6. A BRDF Explorer file, with the claims its author makes for it.
shadecheck_add_conformance(TARGET example_brdf_explorer BRDF_EXPLORER ../brdf-explorer/lambert.brdf
  CLAIMS reciprocal,energy-conserving,isotropic)
