# The C ABI for users' shading code, and the child-process runner that isolates it.
# The C header alone, for plugin authors (installed as shadecheck::plugin_abi).
add_library(shadecheck_plugin_abi INTERFACE)
add_library(shadecheck::plugin_abi ALIAS shadecheck_plugin_abi)
target_include_directories(shadecheck_plugin_abi INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)

add_library(shadecheck_plugin STATIC plugin_library.cpp isolated_process.cpp)
add_library(shadecheck::plugin ALIAS shadecheck_plugin)
target_link_libraries(shadecheck_plugin PUBLIC shadecheck::models shadecheck::io shadecheck::plugin_abi PRIVATE ${CMAKE_DL_LIBS})

# One test plugin: `source` built with KIND defined, as `name`.so.
function(shadecheck_test_plugin name source kind)
  add_library(${name} MODULE ${source})
  target_compile_definitions(${name} PRIVATE ${kind})
  target_link_libraries(${name} PRIVATE shadecheck::plugin_abi m)
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME "${name}")
endfunction()

# The right GGX in float: a case of the differential tests and of the shader benchmark, so it is
# built whenever either is (the release preset builds benchmarks without tests).
if(SHADECHECK_BUILD_TESTS OR SHADECHECK_BUILD_BENCHMARKS)
  shadecheck_test_plugin(ggx_plugin_float32 tests/ggx_plugin.c GGX_PLUGIN_KIND_float32)
endif()

if(SHADECHECK_BUILD_TESTS)
  # Test plugins: one correct, and one for each way a user's code can fail.
  foreach(kind IN ITEMS good segfault abort hang stack_overflow nan garbage no_symbol wrong_abi exit0 printf forks
      duplicate_model duplicate_preset count_zero count_negative count_huge hang_in_create
      control_name allocates bad_precision batch batch_segfault)
    shadecheck_test_plugin(test_plugin_${kind} tests/test_plugin.c TEST_PLUGIN_KIND_${kind})
    list(APPEND test_plugins test_plugin_${kind})
  endforeach()
  # Plugins built against older versions of the header (frozen in tests/v1, tests/v2): they
  # still load, version 1 as float64, neither with batch entry points.
  foreach(version IN ITEMS 1 2)
    add_library(test_plugin_v${version} MODULE tests/test_plugin.c)
    target_compile_definitions(test_plugin_v${version} PRIVATE TEST_PLUGIN_KIND_good)
    target_include_directories(test_plugin_v${version} PRIVATE tests/v${version})
    target_link_libraries(test_plugin_v${version} PRIVATE m)
    set_target_properties(test_plugin_v${version} PROPERTIES PREFIX "" OUTPUT_NAME "test_plugin_v${version}")
    list(APPEND test_plugins test_plugin_v${version})
  endforeach()
  # Lambert, normalised Phong and Oren-Nayar computed in float (declared float32) and in half
  # (_Float16, declared float16), correct and with one planted fault each (tests/float_plugin.c).
  foreach(kind IN ITEMS correct missing_inv_pi negative_grazing pdf_09 anisotropic asymmetric)
    shadecheck_test_plugin(float_plugin_${kind} tests/float_plugin.c FLOAT_PLUGIN_KIND_${kind})
    shadecheck_test_plugin(half_plugin_${kind} tests/float_plugin.c FLOAT_PLUGIN_KIND_${kind})
    target_compile_definitions(half_plugin_${kind} PRIVATE FLOAT_PLUGIN_HALF)
    list(APPEND test_plugins float_plugin_${kind} half_plugin_${kind})
  endforeach()
  # GGX plugins for the differential check: the right one, two wrong but valid ones, the right one
  # in float (also with a planted asymmetry) and in half (also unsquared) for the declared precision.
  foreach(kind IN ITEMS right unsquared schlick4 float32_asymmetric float16 float16_unsquared)
    shadecheck_test_plugin(ggx_plugin_${kind} tests/ggx_plugin.c GGX_PLUGIN_KIND_${kind})
  endforeach()
  add_executable(plugin_probe tests/plugin_probe.cpp)
  target_link_libraries(plugin_probe PRIVATE shadecheck::plugin shadecheck::options)
  shadecheck_add_gtest(plugin_test AREA plugin SOURCES plugin_library_test.cpp isolated_process_test.cpp
    LIBRARIES shadecheck::plugin)
  add_dependencies(plugin_test ${test_plugins} plugin_probe)
  target_compile_definitions(plugin_test PRIVATE TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    PLUGIN_PROBE="$<TARGET_FILE:plugin_probe>")
endif()
