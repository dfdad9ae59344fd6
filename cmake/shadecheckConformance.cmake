# shadecheck_add_conformance: puts a user's reflection models through the whole validator
# suite as CTest tests, with the user's declared claims and presets.
#
# C++ models (a source defining shadecheck::conformanceModels(), see conformance/conformance.h):
#   shadecheck_add_conformance(TARGET my_brdf_tests SOURCES my_conformance.cpp
#                              [LIBRARIES my_brdfs] [TIER quick|full])
#   One CTest test per model × preset (each runs every validator).
#
# A plugin (a MODULE library exporting shadecheck_plugin(), see shadecheck/plugin.h), run in a
# child process so a crash or hang is a failed test, not a lost run:
#   shadecheck_add_conformance(TARGET my_plugin_tests PLUGIN my_plugin MODELS my-ggx [my-other ...]
#                              [TIER quick|full])
#   One CTest test per model: `shadecheck validate --plugin <file> --model <name>`.
#
# Shading code as it ships, compiled and run on Vulkan (lavapipe unless VULKAN_DEVICE names
# another device; examples/glsl/README.md):
#   shadecheck_add_conformance(TARGET my_shader_tests GLSL my_ggx.glsl [more.glsl ...]
#                              [VULKAN_DEVICE NAME|INDEX] [TIER quick|full])
#   shadecheck_add_conformance(TARGET my_hlsl_tests HLSL my_ggx.hlsl [more.hlsl ...] ...)
#   shadecheck_add_conformance(TARGET my_brdf_explorer_tests BRDF_EXPLORER my.brdf [more.brdf ...]
#                              [CLAIMS reciprocal,energy-conserving,isotropic] [VULKAN_DEVICE ...])
#   One CTest test per file, `<target>.<file name without extension>`: `shadecheck validate
#   --glsl <file>` or `--hlsl <file>` (its claims and presets in the FILE.json beside it) or `--brdf-explorer <file>
#   --claims ...` (a .brdf file claims nothing unless CLAIMS says so).
#
# Right function, not just a valid one (every form; docs/reference-values.md):
#   ... REFERENCE <built-in model> [MAP "alpha=roughness^2"] [REFERENCE_VALUES pinned.json]
#       [DIFF_TOLERANCE 1e-5] [DIFF_EVAL_ONLY]
#   Every model of the target is also compared with the built-in model REFERENCE at the mapped
#   parameters, and/or with the values pinned in REFERENCE_VALUES: one more CTest test per model
#   and reference (`<model>__reference`, `<model>__pinned_values` for C++ models;
#   `<target>.<model>.differential`, `<target>.<model>.pinned-values` for a plugin and a shader
#   file). Models with different references go in different targets.
include_guard(GLOBAL)
include(GoogleTest)

# The C++ literal of a string (a raw string literal).
function(_shadecheck_cxx_string out text)
  set(${out} "R\"shadecheck(${text})shadecheck\"" PARENT_SCOPE)
endfunction()

# The reference options: checked, with a FATAL_ERROR for misuse, and returned as the
# `shadecheck validate` arguments of each check (a list per check, separated by `|`).
function(_shadecheck_check_reference target)
  if(ARG_KEYWORDS_MISSING_VALUES)
    foreach(keyword IN LISTS ARG_KEYWORDS_MISSING_VALUES)
      if(keyword STREQUAL "REFERENCE")
        message(FATAL_ERROR "shadecheck_add_conformance(${target}): REFERENCE needs a built-in model name "
                            "(`shadecheck list --no-eval` lists them)")
      endif()
      message(FATAL_ERROR "shadecheck_add_conformance(${target}): ${keyword} needs a value")
    endforeach()
  endif()
  if(DEFINED ARG_MAP AND NOT ARG_REFERENCE)
    message(FATAL_ERROR "shadecheck_add_conformance(${target}): MAP '${ARG_MAP}' needs REFERENCE "
                        "(the built-in model whose parameters it sets)")
  endif()
  if((DEFINED ARG_DIFF_TOLERANCE OR ARG_DIFF_EVAL_ONLY) AND NOT ARG_REFERENCE AND NOT ARG_REFERENCE_VALUES)
    message(FATAL_ERROR "shadecheck_add_conformance(${target}): DIFF_TOLERANCE and DIFF_EVAL_ONLY need REFERENCE "
                        "or REFERENCE_VALUES")
  endif()
  if(DEFINED ARG_DIFF_TOLERANCE)
    if(NOT ARG_DIFF_TOLERANCE MATCHES "^([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][-+]?[0-9]+)?$"
       OR ARG_DIFF_TOLERANCE MATCHES "^[0.]+([eE].*)?$")
      message(FATAL_ERROR "shadecheck_add_conformance(${target}): DIFF_TOLERANCE '${ARG_DIFF_TOLERANCE}' is not a "
                          "positive number")
    endif()
  endif()
  if(ARG_REFERENCE_VALUES)
    get_filename_component(values "${ARG_REFERENCE_VALUES}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    if(NOT EXISTS "${values}" OR IS_DIRECTORY "${values}")
      message(FATAL_ERROR "shadecheck_add_conformance(${target}): REFERENCE_VALUES '${ARG_REFERENCE_VALUES}': no such "
                          "file (${values})")
    endif()
    set(ARG_REFERENCE_VALUES "${values}" PARENT_SCOPE)
  endif()
  # Against the installed package the command exists now: an unknown model fails here, not in
  # every test.
  if(ARG_REFERENCE AND TARGET shadecheck::shadecheck)
    get_target_property(imported shadecheck::shadecheck IMPORTED)
    get_target_property(configurations shadecheck::shadecheck IMPORTED_CONFIGURATIONS)
    if(imported AND configurations)
      list(GET configurations 0 configuration)
      get_target_property(command shadecheck::shadecheck IMPORTED_LOCATION_${configuration})
      execute_process(COMMAND ${command} list --no-eval RESULT_VARIABLE code OUTPUT_VARIABLE listing ERROR_QUIET)
      string(REGEX MATCHALL "(^|\n)[A-Za-z0-9._-]+  " names "${listing}")
      list(TRANSFORM names STRIP)
      if(code EQUAL 0 AND NOT ARG_REFERENCE IN_LIST names)
        list(JOIN names ", " known)
        message(FATAL_ERROR "shadecheck_add_conformance(${target}): REFERENCE '${ARG_REFERENCE}' is not a built-in "
                            "model (known: ${known})")
      endif()
    endif()
  endif()
endfunction()

# The CTest tests of one candidate the shadecheck command runs (a plugin's model, a shader file):
# `name` runs every validator, `name.differential` and `name.pinned-values` the declared
# references. The candidate's own options are the remaining arguments.
function(_shadecheck_add_command_tests name)
  set(candidate ${ARGN})
  add_test(NAME ${name} COMMAND shadecheck::shadecheck validate ${candidate} --tier ${ARG_TIER})
  set(tests ${name})
  set(options)
  if(DEFINED ARG_DIFF_TOLERANCE)
    list(APPEND options --diff-tolerance ${ARG_DIFF_TOLERANCE})
  endif()
  if(ARG_DIFF_EVAL_ONLY)
    list(APPEND options --diff-eval-only)
  endif()
  if(ARG_REFERENCE)
    set(map)
    if(ARG_MAP)
      set(map --map "${ARG_MAP}")
    endif()
    add_test(NAME ${name}.differential
      COMMAND shadecheck::shadecheck validate ${candidate} --reference ${ARG_REFERENCE} ${map} ${options}
              --validator differential --tier ${ARG_TIER})
    list(APPEND tests ${name}.differential)
  endif()
  if(ARG_REFERENCE_VALUES)
    add_test(NAME ${name}.pinned-values
      COMMAND shadecheck::shadecheck validate ${candidate} --reference-values "${ARG_REFERENCE_VALUES}" ${options}
              --validator differential --tier ${ARG_TIER})
    list(APPEND tests ${name}.pinned-values)
  endif()
  set_tests_properties(${tests} PROPERTIES LABELS "shadecheck;${ARG_TIER}")
endfunction()

# One set of tests per shader file: `option` is --glsl, --hlsl or --brdf-explorer.
function(_shadecheck_add_shader_tests option)
  set(device)
  if(ARG_VULKAN_DEVICE)
    set(device --vulkan-device "${ARG_VULKAN_DEVICE}")
  endif()
  foreach(file IN LISTS ARGN)
    get_filename_component(path "${file}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    if(NOT EXISTS "${path}" OR IS_DIRECTORY "${path}")
      message(FATAL_ERROR "shadecheck_add_conformance(${ARG_TARGET}): ${option} '${file}': no such file (${path})")
    endif()
    get_filename_component(stem "${path}" NAME_WE)
    set(claims)
    if(option STREQUAL "--brdf-explorer" AND ARG_CLAIMS)
      set(claims --claims "${ARG_CLAIMS}")
    endif()
    _shadecheck_add_command_tests(${ARG_TARGET}.${stem} ${option} "${path}" ${claims} ${device})
  endforeach()
endfunction()

function(shadecheck_add_conformance)
  cmake_parse_arguments(ARG "DIFF_EVAL_ONLY"
                        "TARGET;PLUGIN;TIER;REFERENCE;MAP;REFERENCE_VALUES;DIFF_TOLERANCE;CLAIMS;VULKAN_DEVICE"
                        "SOURCES;LIBRARIES;MODELS;GLSL;HLSL;BRDF_EXPLORER" ${ARGN})
  if(NOT ARG_TARGET)
    message(FATAL_ERROR "shadecheck_add_conformance: TARGET is required")
  endif()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "shadecheck_add_conformance(${ARG_TARGET}): unknown arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  _shadecheck_check_reference(${ARG_TARGET})
  if(NOT ARG_TIER)
    set(ARG_TIER quick)
  endif()
  if(NOT ARG_TIER MATCHES "^(quick|full)$")
    message(FATAL_ERROR "shadecheck_add_conformance(${ARG_TARGET}): TIER must be quick or full, not '${ARG_TIER}'")
  endif()
  set(forms)
  foreach(form IN ITEMS SOURCES PLUGIN GLSL HLSL BRDF_EXPLORER)
    if(ARG_${form})
      list(APPEND forms ${form})
    endif()
  endforeach()
  list(LENGTH forms count)
  if(count GREATER 1)
    list(JOIN forms ", " given)
    message(FATAL_ERROR "shadecheck_add_conformance(${ARG_TARGET}): give one of SOURCES (C++ models), PLUGIN, GLSL, "
                        "HLSL or BRDF_EXPLORER, not ${given}")
  endif()
  if(ARG_CLAIMS AND NOT ARG_BRDF_EXPLORER)
    message(FATAL_ERROR "shadecheck_add_conformance(${ARG_TARGET}): CLAIMS is for BRDF_EXPLORER files (a GLSL or HLSL "
                        "file states its claims in its .json, a plugin or C++ model in its description)")
  endif()
  if(ARG_VULKAN_DEVICE AND NOT ARG_GLSL AND NOT ARG_HLSL AND NOT ARG_BRDF_EXPLORER)
    message(FATAL_ERROR "shadecheck_add_conformance(${ARG_TARGET}): VULKAN_DEVICE is for GLSL, HLSL and BRDF_EXPLORER files")
  endif()
  if(ARG_SOURCES)
    # The declared reference, compiled in (conformance/conformance_reference.h).
    _shadecheck_cxx_string(reference "${ARG_REFERENCE}")
    _shadecheck_cxx_string(map "${ARG_MAP}")
    _shadecheck_cxx_string(values "${ARG_REFERENCE_VALUES}")
    if(NOT DEFINED ARG_DIFF_TOLERANCE)
      set(ARG_DIFF_TOLERANCE 0)
    endif()
    if(ARG_DIFF_EVAL_ONLY)
      set(eval_only true)
    else()
      set(eval_only false)
    endif()
    set(generated "${CMAKE_CURRENT_BINARY_DIR}/${ARG_TARGET}_reference.cpp")
    file(CONFIGURE OUTPUT "${generated}" CONTENT [[
// Generated by shadecheck_add_conformance(TARGET @ARG_TARGET@): the declared reference.
#include "conformance/conformance_reference.h"

shadecheck::ConformanceReference shadecheck::conformanceReference() {
    return {@reference@, @map@, @values@, @ARG_DIFF_TOLERANCE@, @eval_only@};
}
]] @ONLY)
    add_executable(${ARG_TARGET} ${ARG_SOURCES} "${generated}")
    if(ARG_REFERENCE_VALUES)
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${ARG_REFERENCE_VALUES}")
    endif()
    # Whole archive: the test cases live in static initialisers nothing else references.
    target_link_libraries(${ARG_TARGET} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,shadecheck::conformance>" ${ARG_LIBRARIES})
    gtest_discover_tests(${ARG_TARGET} TEST_PREFIX "${ARG_TARGET}."
      PROPERTIES ENVIRONMENT "SHADECHECK_TIER=${ARG_TIER}" LABELS "shadecheck;${ARG_TIER}"
      DISCOVERY_TIMEOUT 60)
  elseif(ARG_PLUGIN)
    if(NOT ARG_MODELS)
      message(FATAL_ERROR "shadecheck_add_conformance(${ARG_TARGET}): PLUGIN needs MODELS (the plugin's model names)")
    endif()
    foreach(model IN LISTS ARG_MODELS)
      _shadecheck_add_command_tests(${ARG_TARGET}.${model} --plugin $<TARGET_FILE:${ARG_PLUGIN}> --model ${model})
    endforeach()
  elseif(ARG_GLSL)
    _shadecheck_add_shader_tests(--glsl ${ARG_GLSL})
  elseif(ARG_HLSL)
    _shadecheck_add_shader_tests(--hlsl ${ARG_HLSL})
  elseif(ARG_BRDF_EXPLORER)
    _shadecheck_add_shader_tests(--brdf-explorer ${ARG_BRDF_EXPLORER})
  else()
    message(FATAL_ERROR "shadecheck_add_conformance(${ARG_TARGET}): give SOURCES (C++ models), PLUGIN, GLSL, HLSL or "
                        "BRDF_EXPLORER")
  endif()
endfunction()
