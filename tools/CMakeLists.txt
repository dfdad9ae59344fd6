# The executables that are not the shadecheck command, outside the libraries, so that no library
# folder holds a main that pulls in a layer above it.

# The reference tool: export a scene to POV-Ray SDL, render it, compare with a reference (the
# render, compare and report commands run it as a child process: OpenImageIO's start-up stays out
# of the command).
add_executable(shadecheck_scene scene_tool.cpp)
target_link_libraries(shadecheck_scene PRIVATE shadecheck::render_io shadecheck::report shadecheck::options)

# The scene tool on emulated CPUs (QEMU), one per instruction-set level the program dispatches
# on, each named with an ISA it lacks. QEMU runs it 3-4 times slower than native, so the quick
# tier has every scene on the AVX2 EPYC without AVX-512 (the commonest such CPU), and on the
# others the scenes that reach the most paths (shadows, several lights, reflection, the mesh,
# the area light); the full tier has every scene on every model. Not in a sanitizer build, whose
# shadow memory QEMU's user-mode address space does not hold, and which tests memory, not CPUs.
if(SHADECHECK_BUILD_TESTS AND NOT SHADECHECK_SANITIZE)
  function(shadecheck_emulated_cpu_test model lacking tier)
    set(name render.EmulatedCpu.${model}.${tier})
    add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/emulated_cpu_test.sh ${model} ${lacking}
      $<TARGET_FILE:shadecheck_scene> ${PROJECT_SOURCE_DIR}/references ${ARGN})
    set_tests_properties(${name} PROPERTIES LABELS ${tier} SKIP_RETURN_CODE 77 TIMEOUT 900)
  endfunction()
  file(GLOB every_scene RELATIVE "${PROJECT_SOURCE_DIR}/references" "${PROJECT_SOURCE_DIR}/references/*/scene.json")
  list(TRANSFORM every_scene REPLACE "/scene.json$" "")
  list(SORT every_scene)
  set(path_scenes 02_default_finish_shadow 05_specular_metallic 14_reflection_max_trace_level 19_mesh_100k
    20_extended_light)
  shadecheck_emulated_cpu_test(EPYC-Milan avx512 quick ${every_scene})
  foreach(model_lacking IN ITEMS SandyBridge:avx2 Nehalem:avx Conroe:sse4.2)
    string(REPLACE ":" ";" model_lacking "${model_lacking}")
    list(GET model_lacking 0 model)
    list(GET model_lacking 1 lacking)
    shadecheck_emulated_cpu_test(${model} ${lacking} quick ${path_scenes})
    shadecheck_emulated_cpu_test(${model} ${lacking} full ${every_scene})
  endforeach()
endif()
