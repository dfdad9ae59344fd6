# The Embree renderer: scenes, the POV-Ray exporter, the integrators and image comparison.
add_library(shadecheck_render STATIC
  scene.cpp
  scene_features.cpp
  mesh.cpp
  camera.cpp
  ray_tracer.cpp
  shape_list.cpp
  lights.cpp
  povray_integrator.cpp
  direct_integrator.cpp
  furnace_integrator.cpp
  renderer.cpp
  image.cpp
  image_compare.cpp
  povray_export.cpp)
add_library(shadecheck::render ALIAS shadecheck_render)
# The packet stages on SIMD double batches, one build per ISA, chosen at run time: primary rays
# (primary_rays.h), the shape list's queries (shape_list_kernels.h), Embree's packets set up
# (embree_lanes.h), mesh hits refined in double (triangle_hits.h), the direct light
# (packet_lighting.h).
shadecheck_add_isa_kernels(shadecheck_render AREA render
  SOURCES shape_list_kernels.cpp packet_lighting_kernels.cpp primary_ray_kernels.cpp embree_lane_kernels.cpp
    triangle_hit_kernels.cpp
  LIBRARIES shadecheck::models embree)
target_link_libraries(shadecheck_render
  PUBLIC shadecheck::models shadecheck::options
  PRIVATE shadecheck::io embree TBB::tbb nlohmann_json::nlohmann_json)

# Image files, apart from the renderer: OpenImageIO pulls in ~250 shared libraries and costs about
# 0.7 s of start-up in every process that links it.
add_library(shadecheck_render_io STATIC image_io.cpp)
add_library(shadecheck::render_io ALIAS shadecheck_render_io)
target_link_libraries(shadecheck_render_io PUBLIC shadecheck::render PRIVATE shadecheck::io PkgConfig::OIIO)

if(SHADECHECK_BUILD_TESTS)
  shadecheck_add_gtest(render_test AREA render
    SOURCES
      scene_test.cpp
      camera_test.cpp
      image_test.cpp
      povray_export_test.cpp
      povray_integrator_test.cpp
      povray_finish_agreement_test.cpp
      direct_integrator_test.cpp
      furnace_integrator_test.cpp
    LIBRARIES shadecheck::render embree nlohmann_json::nlohmann_json)
  target_compile_definitions(render_test PRIVATE
    SHADECHECK_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/references")

  shadecheck_add_gtest(render_image_test AREA render
    SOURCES image_io_test.cpp distant_approximation_test.cpp
    LIBRARIES shadecheck::render_io)
  target_compile_definitions(render_image_test PRIVATE
    SHADECHECK_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/references")

  # Under every instruction set Embree can be held to (render.<isa>.*): one CTest entry per
  # reference scene, our render against the committed POV-Ray EXR, and the packet queries against
  # the one-ray ones.
  shadecheck_add_gtest(render_isa_test EVERY_ISA AREA render
    SOURCES reference_test.cpp packet_test.cpp
    LIBRARIES shadecheck::render_io embree)
  target_compile_definitions(render_isa_test PRIVATE
    SHADECHECK_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/references")

  # A fresh POV-Ray render of every reference equals the committed one (needs povray; slow).
  shadecheck_add_gtest(render_regenerate_test TIER full AREA render
    SOURCES regenerate_test.cpp
    LIBRARIES shadecheck::render_io)
  target_compile_definitions(render_regenerate_test PRIVATE
    SHADECHECK_REFERENCES_DIR="${PROJECT_SOURCE_DIR}/references")
endif()
