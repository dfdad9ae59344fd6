# The property validators and the statistics they rest on. Uses models only.
find_package(TBB CONFIG REQUIRED)

add_library(shadecheck_validators STATIC
  albedo.cpp
  differential.cpp
  directions.cpp
  energy.cpp
  finiteness.cpp
  furnace.cpp
  isotropy.cpp
  parameter_map.cpp
  pinned_values.cpp
  reciprocity.cpp
  result.cpp
  sampling.cpp
  stability.cpp
  statistics.cpp
  suite.cpp)
add_library(shadecheck::validators ALIAS shadecheck_validators)
target_link_libraries(shadecheck_validators PUBLIC shadecheck::models shadecheck::options PRIVATE TBB::tbb)

if(SHADECHECK_BUILD_TESTS)
  # Unit tests of the statistics and validators, the broken variants, and the false-alarm rate.
  shadecheck_add_gtest(validators_test AREA validators
    SOURCES
      statistics_test.cpp
      validators_test.cpp
      broken_models_test.cpp
      differential_test.cpp
      samples_only_test.cpp
    LIBRARIES shadecheck::validators)
  # The differential check's tolerance over every built-in model × preset (about a second): full tier.
  shadecheck_add_gtest(validators_differential_full_test TIER full AREA validators
    SOURCES differential_full_test.cpp
    LIBRARIES shadecheck::validators)
  # The false-alarm rate over 100 seeds (about 10 s): full tier.
  shadecheck_add_gtest(validators_false_alarm_test TIER full AREA validators
    SOURCES false_alarm_test.cpp
    LIBRARIES shadecheck::validators)
  # Every built-in model × preset × validator: one CTest entry per case, per tier.
  shadecheck_add_gtest(validators_suite_quick_test AREA validators
    SOURCES suite_case_test.cpp suite_quick_test.cpp
    LIBRARIES shadecheck::validators)
  shadecheck_add_gtest(validators_suite_full_test TIER full AREA validators
    SOURCES suite_case_test.cpp suite_full_test.cpp
    LIBRARIES shadecheck::validators)
endif()

# Every built-in model's float instantiation through the whole quick suite: no verdict fails, as a
# correct float BRDF must pass (issue 15). About 30 s on 2 cores; a property of the models and
# validators, so not among the sanitizer build's tests.
if(SHADECHECK_BUILD_TESTS)
  add_test(NAME validators.Precision.EveryBuiltInModelPassesTheQuickSuiteInFloat32
    COMMAND shadecheck validate --precision float32 --json ${CMAKE_CURRENT_BINARY_DIR}/float32-suite.json)
  set_tests_properties(validators.Precision.EveryBuiltInModelPassesTheQuickSuiteInFloat32 PROPERTIES LABELS quick)
  # The same for the models with a binary16 instantiation (tag float16), in half precision.
  add_test(NAME validators.Precision.EveryFloat16ModelPassesTheQuickSuiteInFloat16
    COMMAND shadecheck validate --precision float16 --tag float16 --json ${CMAKE_CURRENT_BINARY_DIR}/float16-suite.json)
  set_tests_properties(validators.Precision.EveryFloat16ModelPassesTheQuickSuiteInFloat16 PROPERTIES LABELS quick)
endif()
