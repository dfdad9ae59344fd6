# The reflection models and the shading maths they share. Uses nothing else of the project.
add_library(shadecheck_models STATIC
  isa.cpp
  parameters.cpp
  registry.cpp)
add_library(shadecheck::models ALIAS shadecheck_models)
target_link_libraries(shadecheck_models PUBLIC shadecheck::options)

# Batch (SIMD) evaluation: every ISA's kernels in one library, chosen at run time (batch_eval.h).
# In-tree only: the installed package is the scalar models.
add_library(shadecheck_batch STATIC batch_eval.cpp)
add_library(shadecheck::batch ALIAS shadecheck_batch)
target_link_libraries(shadecheck_batch PUBLIC shadecheck::models shadecheck::options)
shadecheck_add_isa_kernels(shadecheck_batch AREA models SOURCES batch_kernels.cpp LIBRARIES shadecheck::models)

if(SHADECHECK_BUILD_TESTS)
  shadecheck_add_gtest(models_test AREA models
    SOURCES
      frame_test.cpp
      rng_test.cpp
      warps_test.cpp
      parameters_test.cpp
      precision_test.cpp
      half_test.cpp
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

  # Every ISA's batch kernels against the scalar path, in one executable: each ISA the CPU lacks
  # is skipped with its reason (models.Simd.*).
  shadecheck_add_gtest(models_simd_test AREA models SOURCES simd_test.cpp LIBRARIES shadecheck::batch xsimd)
endif()
