# Installs shadecheck into a scratch prefix, builds examples/conformance against it as a user
# would, runs its CTest, and checks that exactly the correct BRDFs pass and the broken ones fail
# with the gate's message (the wrong-but-valid GGX pair: only their differential tests).
cmake_minimum_required(VERSION 3.25)
set(prefix ${WORK_DIR}/prefix)
set(example_build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

# SANITIZE (e.g. "address,undefined"): the installed libraries are instrumented, so the example
# is compiled and linked with the same sanitizers, as a sanitized user project would be.
set(sanitizer_flags)
if(SANITIZE)
  set(flags "-fsanitize=${SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all")
  set(sanitizer_flags "-DCMAKE_C_FLAGS=${flags}" "-DCMAKE_CXX_FLAGS=${flags}"
      "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=${SANITIZE}" "-DCMAKE_MODULE_LINKER_FLAGS=-fsanitize=${SANITIZE}")
endif()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/conformance -B ${example_build} -G Ninja
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} ${sanitizer_flags})
run(${CMAKE_COMMAND} --build ${example_build})
execute_process(COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${example_build} --output-on-failure -j2
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")

# Expected: the correct models pass, the broken ones fail, nothing else.
foreach(name IN ITEMS "example_cpp_conformance.Shadecheck/Conformance.VerdictsMatchTheClaims/my_phong__typical"
                      "example_plugin_conformance.example-lambert")
  if(NOT out MATCHES "${name}[^\n]* Passed")
    message(FATAL_ERROR "expected '${name}' to pass")
  endif()
endforeach()
foreach(name IN ITEMS "example_cpp_conformance.Shadecheck/Conformance.VerdictsMatchTheClaims/my_phong_broken_pdf__typical"
                      "example_plugin_conformance.example-lambert-missing-pi")
  if(NOT out MATCHES "${name}[^\n]*\\*\\*\\*Failed")
    message(FATAL_ERROR "expected '${name}' to fail")
  endif()
endforeach()
# The gate says why: the broken pdf is caught by the sampling validator, the missing 1/pi by
# the energy validator, each with its reproduce command.
if(NOT out MATCHES "FAIL  sampling  my-phong-broken-pdf/typical")
  message(FATAL_ERROR "the broken pdf was not rejected by the sampling validator")
endif()
if(NOT out MATCHES "FAIL  energy  example-lambert-missing-pi/typical")
  message(FATAL_ERROR "the missing 1/pi was not rejected by the energy validator")
endif()
if(NOT out MATCHES "reproduce: shadecheck validate --plugin")
  message(FATAL_ERROR "the plugin failure carries no reproduce command")
endif()
# Wrong but valid: the GGX that forgot to square the roughness (C++) and the one with Schlick's
# exponent 4 (plugin) pass every property test, at every preset, and fail only the comparison
# with their declared reference; the correct GGX passes both.
foreach(name IN ITEMS "example_cpp_differential.Shadecheck/Conformance.VerdictsMatchTheClaims/my_ggx__typical"
                      "example_cpp_differential.Shadecheck/Conformance.VerdictsMatchTheClaims/my_ggx_unsquared__typical"
                      "example_cpp_differential.Shadecheck/Differential.MatchesTheReference/my_ggx__reference"
                      "example_plugin_differential.studio-ggx"
                      "example_plugin_differential.studio-ggx-schlick4"
                      "example_plugin_differential.studio-ggx.differential")
  if(NOT out MATCHES "${name} [^\n]* Passed")
    message(FATAL_ERROR "expected '${name}' to pass")
  endif()
endforeach()
if(out MATCHES "VerdictsMatchTheClaims/my_ggx[^\n]*\\*\\*\\*Failed")
  message(FATAL_ERROR "a property test of the GGX models failed: they are valid BRDFs")
endif()
foreach(name IN ITEMS "example_cpp_differential.Shadecheck/Differential.MatchesTheReference/my_ggx_unsquared__reference"
                      "example_plugin_differential.studio-ggx-schlick4.differential")
  if(NOT out MATCHES "${name} [^\n]*\\*\\*\\*Failed")
    message(FATAL_ERROR "expected '${name}' to fail")
  endif()
endforeach()
foreach(model IN ITEMS my-ggx-unsquared studio-ggx-schlick4)
  if(NOT out MATCHES "FAIL  differential  ${model}/sweep")
    message(FATAL_ERROR "${model} was not rejected by the differential check")
  endif()
endforeach()
if(NOT out MATCHES "reproduce: shadecheck validate --plugin [^\n]* --reference cook-torrance-ggx-smith-correlated-schlick")
  message(FATAL_ERROR "the plugin's differential failure carries no reproduce command")
endif()
# Shaders on lavapipe: the GLSL GGX and the .brdf Lambert pass every validator, the GLSL GGX also the
# comparison with the built-in GGX; the unsquared GLSL GGX is a valid BRDF that fails only that.
foreach(name IN ITEMS "example_glsl.ggx" "example_glsl.ggx.differential" "example_glsl.ggx-unsquared"
                      "example_brdf_explorer.lambert")
  if(NOT out MATCHES "${name} [^\n]* Passed")
    message(FATAL_ERROR "expected '${name}' to pass")
  endif()
endforeach()
if(NOT out MATCHES "example_glsl.ggx-unsquared.differential [^\n]*\\*\\*\\*Failed")
  message(FATAL_ERROR "expected 'example_glsl.ggx-unsquared.differential' to fail")
endif()
if(NOT out MATCHES "FAIL  differential  ggx-unsquared/sweep[^\n]*\n[^\n]*reproduce: shadecheck validate --glsl ")
  message(FATAL_ERROR "the unsquared GLSL GGX was not rejected by the differential check with a reproduce command")
endif()
message(STATUS "example project: correct BRDFs pass, broken BRDFs are rejected, the wrong-but-valid GGX only by "
               "the differential check; the same for GLSL and BRDF Explorer shaders")
