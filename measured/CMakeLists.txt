# Measured BRDFs: a simulated gonioreflectometer, tabulated BRDFs (plain and MERL layouts) as
# models, the MERL .binary format, parameter fitting and spherical-harmonic projection.
find_package(Eigen3 CONFIG REQUIRED)

add_library(shadecheck_measured STATIC
  lookup_model.cpp
  tabulated_brdf.cpp
  gonioreflectometer.cpp
  merl_brdf.cpp
  merl_file.cpp
  fit.cpp
  spherical_harmonics.cpp)
add_library(shadecheck::measured ALIAS shadecheck_measured)
target_link_libraries(shadecheck_measured PUBLIC shadecheck::models PRIVATE shadecheck::io Eigen3::Eigen)

# Prints the trade figures: error against table resolution, SH order and fitted model.
add_executable(measured_figures measured_figures.cpp)
target_link_libraries(measured_figures PRIVATE shadecheck::measured shadecheck::options)


if(SHADECHECK_BUILD_TESTS)
  shadecheck_add_gtest(measured_test AREA measured
    SOURCES
      tabulated_brdf_test.cpp
      gonioreflectometer_test.cpp
      merl_brdf_test.cpp
      merl_file_test.cpp
      fit_test.cpp
      spherical_harmonics_test.cpp
    LIBRARIES shadecheck::measured)
endif()

# The validation suite applied to tabulated models (its own executable: it links the validators).
if(SHADECHECK_BUILD_TESTS)
  shadecheck_add_gtest(measured_validators_test AREA measured
    SOURCES measured_validators_test.cpp
    LIBRARIES shadecheck::measured shadecheck::validators)
endif()
