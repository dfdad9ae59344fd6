# shadecheck_add_conformance's misuse messages, in script mode (cmake -P, milliseconds a case):
# each case calls the function with bad arguments in a child cmake and must stop with its
# FATAL_ERROR message. Run as: cmake -DMODULE=<shadecheckConformance.cmake> -DWORK_DIR=<dir> -P this.
cmake_minimum_required(VERSION 3.25)
if(NOT CASE)
  file(MAKE_DIRECTORY ${WORK_DIR})
  file(WRITE ${WORK_DIR}/pinned.json "{}")
  set(cases
    "SOURCES a.cpp REFERENCE|REFERENCE needs a built-in model name"
    "SOURCES a.cpp MAP alpha=roughness^2|MAP 'alpha=roughness^2' needs REFERENCE"
    "PLUGIN p MODELS m MAP alpha=1|MAP 'alpha=1' needs REFERENCE"
    "SOURCES a.cpp REFERENCE lambert MAP|MAP needs a value"
    "SOURCES a.cpp REFERENCE_VALUES nothere.json|REFERENCE_VALUES 'nothere.json': no such file"
    "SOURCES a.cpp REFERENCE lambert DIFF_TOLERANCE 0|DIFF_TOLERANCE '0' is not a positive number"
    "SOURCES a.cpp REFERENCE lambert DIFF_TOLERANCE -1e-5|DIFF_TOLERANCE '-1e-5' is not a positive number"
    "SOURCES a.cpp REFERENCE lambert DIFF_TOLERANCE tight|DIFF_TOLERANCE 'tight' is not a positive number"
    "SOURCES a.cpp DIFF_EVAL_ONLY|DIFF_TOLERANCE and DIFF_EVAL_ONLY need REFERENCE or REFERENCE_VALUES"
    "REFERNCE lambert SOURCES a.cpp|unknown arguments: REFERNCE")
  set(failures 0)
  foreach(case IN LISTS cases)
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 arguments)
    list(GET parts 1 expected)
    execute_process(COMMAND ${CMAKE_COMMAND} -DMODULE=${MODULE} -DWORK_DIR=${WORK_DIR} "-DCASE=${arguments}"
                            -P ${CMAKE_CURRENT_LIST_FILE}
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    string(REGEX REPLACE "\n *" " " err "${err}")  # CMake wraps messages
    string(FIND "${err}" "${expected}" at)
    if(code EQUAL 0 OR at EQUAL -1)
      message(SEND_ERROR "shadecheck_add_conformance(TARGET t ${arguments}): expected an error with '${expected}', "
                         "got (exit ${code}): ${err}")
      math(EXPR failures "${failures} + 1")
    endif()
  endforeach()
  list(LENGTH cases total)
  if(failures EQUAL 0)
    message(STATUS "all ${total} misuses stopped with their message")
  endif()
  return()
endif()

# One case: the function's argument checks run before it defines anything.
include(${MODULE})
set(CMAKE_CURRENT_SOURCE_DIR ${WORK_DIR})
separate_arguments(arguments UNIX_COMMAND "${CASE}")
shadecheck_add_conformance(TARGET t ${arguments})
