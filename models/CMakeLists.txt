# The reflection models and the shading maths they share. Uses nothing else of the project.
add_library(shadecheck_models STATIC
  parameters.cpp
  registry.cpp)
add_library(shadecheck::models ALIAS shadecheck_models)
target_link_libraries(shadecheck_models PUBLIC shadecheck::options)

if(SHADECHECK_BUILD_TESTS)
  shadecheck_add_gtest(models_test AREA models
    SOURCES
      frame_test.cpp
      rng_test.cpp
      warps_test.cpp
      parameters_test.cpp
      fresnel_test.cpp
      lambert_test.cpp
      mirror_test.cpp
      phong_test.cpp
      blinn_phong_test.cpp
      microfacet_test.cpp
      cook_torrance_test.cpp
      blinn_test.cpp
      kulla_conty_test.cpp
      pow_test.cpp
      oren_nayar_test.cpp
      lommel_seeliger_test.cpp
      ward_test.cpp
      povray_finish_test.cpp
      registry_test.cpp
    LIBRARIES shadecheck::models)

  # The batch instantiations, built for AVX2 (8 lanes) and AVX-512 (16 lanes) in executables of
  # their own (models/simd.h explains why no scalar code may be compiled for a wider ISA than the
  # rest of a program). Each is registered only where the build machine can run its ISA; the
  # AVX-512 tests are named models.avx512.Simd.*.
  file(READ /proc/cpuinfo cpuinfo)
  if(cpuinfo MATCHES " avx2 ")
    shadecheck_add_gtest(models_simd_test AREA models SOURCES simd_test.cpp LIBRARIES shadecheck::models xsimd)
    target_compile_options(models_simd_test PRIVATE -march=x86-64-v3
      -Wno-uninitialized -Wno-maybe-uninitialized -Wno-array-bounds)
  else()
    message(STATUS "shadecheck: this CPU lacks AVX2; the SIMD batch tests are not built")
  endif()
  if(cpuinfo MATCHES " avx512f ")
    shadecheck_add_gtest(models_simd_test_avx512 AREA models.avx512 SOURCES simd_test.cpp
      LIBRARIES shadecheck::models xsimd)
    target_compile_options(models_simd_test_avx512 PRIVATE -march=x86-64-v4 -mprefer-vector-width=512
      -Wno-uninitialized -Wno-maybe-uninitialized -Wno-array-bounds)
  endif()
endif()
