# The executables that are not the shadecheck command, outside the libraries, so that no library
# folder holds a main that pulls in a layer above it.

# The reference tool: export a scene to POV-Ray SDL, render it, compare with a reference (the
# render, compare and report commands run it as a child process: OpenImageIO's start-up stays out
# of the command).
add_executable(shadecheck_scene scene_tool.cpp)
target_link_libraries(shadecheck_scene PRIVATE shadecheck::render_io shadecheck::report shadecheck::options)

# The programs on emulated CPUs (QEMU), one per instruction-set level the program dispatches on,
# each named with an ISA it lacks and the batch kernels it must skip:
# - render.EmulatedCpu.<model>: the scene tool refuses that ISA, then passes its reference scenes
#   on the ISA it picks there. QEMU runs it 3-4 times slower than native, so the quick tier has
#   every scene on the AVX2 EPYC without AVX-512 (the commonest such CPU), and on the others the
#   scenes that reach the most paths (shadows, several lights, reflection, the mesh, the area
#   light); the full tier has every scene on every model.
# - cli.EmulatedCpu.<model>.Starts: the shadecheck command starts (every library's static
#   initialisers run, the batch kernels' among them) and prints its usage.
# - bench.EmulatedCpu.<model>.BatchKernelsEqualScalar: the batch benchmark runs the kernels the
#   CPU has, says which it skipped, and finds Lambert and GGX equal to the scalar path to the bit.
# Not in a sanitizer build, whose shadow memory QEMU's user-mode address space does not hold, and
# which tests memory, not CPUs.
if(SHADECHECK_BUILD_TESTS AND NOT SHADECHECK_SANITIZE)
  set(on_emulated_cpu ${CMAKE_CURRENT_SOURCE_DIR}/on_emulated_cpu.sh)
  file(GLOB every_scene RELATIVE "${PROJECT_SOURCE_DIR}/references" "${PROJECT_SOURCE_DIR}/references/*/scene.json")
  list(TRANSFORM every_scene REPLACE "/scene.json$" "")
  list(SORT every_scene)
  set(path_scenes 02_default_finish_shadow 05_specular_metallic 14_reflection_max_trace_level 19_mesh_100k
    20_extended_light)
  function(shadecheck_emulated_cpu_scenes model lacking tier)
    add_test(NAME render.EmulatedCpu.${model}.${tier}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/emulated_cpu_test.sh ${model} ${lacking}
        $<TARGET_FILE:shadecheck_scene> ${PROJECT_SOURCE_DIR}/references ${ARGN})
    set_tests_properties(render.EmulatedCpu.${model}.${tier} PROPERTIES LABELS ${tier} SKIP_RETURN_CODE 77
      TIMEOUT 900)
  endfunction()
  # EVERY_SCENE_QUICK: the quick tier has every scene, and there is no full-tier entry.
  function(shadecheck_emulated_cpu_tests model)
    cmake_parse_arguments(ARG "EVERY_SCENE_QUICK" "LACKS;SKIPS" "" ${ARGN})
    if(ARG_EVERY_SCENE_QUICK)
      shadecheck_emulated_cpu_scenes(${model} ${ARG_LACKS} quick ${every_scene})
    else()
      shadecheck_emulated_cpu_scenes(${model} ${ARG_LACKS} quick ${path_scenes})
      shadecheck_emulated_cpu_scenes(${model} ${ARG_LACKS} full ${every_scene})
    endif()
    add_test(NAME cli.EmulatedCpu.${model}.Starts
      COMMAND ${on_emulated_cpu} ${model} --expect "^Usage:" $<TARGET_FILE:shadecheck> --help)
    set_tests_properties(cli.EmulatedCpu.${model}.Starts PROPERTIES LABELS quick SKIP_RETURN_CODE 77)
    if(SHADECHECK_BUILD_BENCHMARKS)
      add_test(NAME bench.EmulatedCpu.${model}.BatchKernelsEqualScalar
        COMMAND ${on_emulated_cpu} ${model} --expect "^simd_skipped: ${ARG_SKIPS}: this CPU"
          $<TARGET_FILE:shadecheck_bench_batch>
          "--benchmark_filter=batch/[^/]+/(lambert|cook-torrance-ggx-smith-correlated-schlick)/1024$"
          --benchmark_min_time=0.01)
      set_tests_properties(bench.EmulatedCpu.${model}.BatchKernelsEqualScalar PROPERTIES LABELS quick
        SKIP_RETURN_CODE 77 FAIL_REGULAR_EXPRESSION "bitMismatchesVsScalar=[1-9]")
    endif()
  endfunction()
  shadecheck_emulated_cpu_tests(EPYC-Milan EVERY_SCENE_QUICK LACKS avx512 SKIPS "avx512")
  shadecheck_emulated_cpu_tests(SandyBridge LACKS avx2 SKIPS "avx2, avx512")
  shadecheck_emulated_cpu_tests(Nehalem LACKS avx SKIPS "avx2, avx512")
  shadecheck_emulated_cpu_tests(Conroe LACKS sse4.2 SKIPS "sse4.2, avx2, avx512")
endif()
