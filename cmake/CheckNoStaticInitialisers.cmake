# Fails if an object file in OBJECTS (separated by |) has a dynamic initialiser (an .init_array or
# .ctors section): code in a per-ISA kernel object that runs at start-up, before anything has
# checked that the CPU has that ISA, would crash every run on a CPU without it. A sanitizer's own
# module constructor (in a prioritised section, .init_array.NNNNN, as AddressSanitizer's) is
# allowed: it only registers the object's globals, and sanitizer builds run on our machines.
string(REPLACE "|" ";" objects "${OBJECTS}")
set(failing "")
set(count 0)
foreach(object IN LISTS objects)
  execute_process(COMMAND readelf -S -W "${object}" OUTPUT_VARIABLE sections RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "readelf could not read ${object}")
  endif()
  math(EXPR count "${count} + 1")
  if(sections MATCHES "\\.init_array +INIT_ARRAY|\\.ctors +PROGBITS")
    list(APPEND failing "${object}")
  endif()
endforeach()
if(failing)
  list(JOIN failing "\n  " listed)
  message(FATAL_ERROR "kernel objects with a dynamic initialiser (make the object constexpr, or a "
                      "function-local static reached only on its ISA):\n  ${listed}")
endif()
message(STATUS "${count} kernel objects, none with a dynamic initialiser")
