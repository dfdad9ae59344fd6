# Compile options as INTERFACE targets, linked by every shadecheck target (no global flags).

add_library(shadecheck_options INTERFACE)
add_library(shadecheck::options ALIAS shadecheck_options)
target_compile_features(shadecheck_options INTERFACE cxx_std_20)
target_include_directories(shadecheck_options INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/shadecheck>)
# Our own warnings and floating-point rules apply to our build only ($<BUILD_INTERFACE>): an
# installed package must not impose them on a user's code.
target_compile_options(shadecheck_options INTERFACE $<BUILD_INTERFACE:
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${SHADECHECK_WARNINGS_AS_ERRORS}>:-Werror>
  # Validators compare precisions to the last ulp: never fast-math, and no contraction into FMA
  # that differs between instantiations.
  -fno-fast-math -ffp-contract=off>)

if(SHADECHECK_SANITIZE)
  target_compile_options(shadecheck_options INTERFACE
    $<BUILD_INTERFACE:-fsanitize=${SHADECHECK_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all>)
  target_link_options(shadecheck_options INTERFACE $<BUILD_INTERFACE:-fsanitize=${SHADECHECK_SANITIZE}>)
endif()

# The instruction sets a test can be forced down to (models/isa.h), lowest first.
set(SHADECHECK_ISAS sse2 sse4.2 avx avx2 avx512)

# Registers a GoogleTest executable with CTest, one CTest entry per test case, named
# "<area>.<Suite>.<Test>" and labelled with its tier ("quick" runs on every change, "full" is the
# thorough tier): `ctest -L quick -R '^models\.'`. (CMake 3.25's gtest_discover_tests drops all
# but the first of several LABELS, so the area goes in the name.) With EVERY_ISA, every test case
# is registered once per instruction set in SHADECHECK_ISAS, run with SHADECHECK_ISA set to it and
# named "<area>.<isa>.<Suite>.<Test>", so that a machine with AVX-512 also tests the 8- and 4-wide
# paths; the tests skip themselves, saying why, under an ISA the CPU lacks
# (models/isa_test_support.h).
function(shadecheck_add_gtest target)
  cmake_parse_arguments(ARG "EVERY_ISA" "TIER;AREA" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_TIER)
    set(ARG_TIER quick)
  endif()
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ${ARG_LIBRARIES} GTest::gtest GTest::gtest_main shadecheck::options)
  set(runs plain)  # one run, SHADECHECK_ISA left as it is
  if(ARG_EVERY_ISA)
    set(runs ${SHADECHECK_ISAS})
  endif()
  foreach(run IN LISTS runs)
    if(run STREQUAL "plain")
      set(prefix "${ARG_AREA}.")
      set(properties LABELS "${ARG_TIER}")
    else()
      set(prefix "${ARG_AREA}.${run}.")
      set(properties LABELS "${ARG_TIER}" ENVIRONMENT "SHADECHECK_ISA=${run}")
    endif()
    gtest_discover_tests(${target}
      TEST_PREFIX "${prefix}"
      PROPERTIES ${properties}
      # Discovered when CTest runs, so a test that enumerates data (a new reference scene) is seen
      # without relinking.
      DISCOVERY_MODE PRE_TEST
      DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

# Compiler flags of each batch-kernel instruction set (models/batch_eval.h).
set(SHADECHECK_KERNEL_FLAGS_sse2 -march=x86-64 -mtune=generic)
set(SHADECHECK_KERNEL_FLAGS_sse4.2 -march=x86-64-v2 -mtune=generic)
set(SHADECHECK_KERNEL_FLAGS_avx2 -march=x86-64-v3)
set(SHADECHECK_KERNEL_FLAGS_avx512 -march=x86-64-v4 -mprefer-vector-width=512)

# Adds the SOURCES, compiled once per instruction set of the batch kernels (sse2, sse4.2, avx2,
# avx512), to `target`: one binary holds every ISA's kernels and chooses at run time. -fno-weak
# makes every inline function and template instantiation in those objects local to its object,
# so the linker can never hand the rest of the program a copy compiled for a wider ISA (a weak
# definition is otherwise taken from whichever object comes first). With -fno-weak GCC 12 warns,
# with no option to turn it off, that each inline variable gets a copy per object, which is what
# is wanted here (they are constants); so warnings are off for these objects alone: the same
# headers are compiled with every warning, fatal, in every other translation unit.
#
# With SHADECHECK_BUILD_TESTS, CTest checks (<AREA>.IsaKernels.ObjectsHaveNoStaticInitialisers)
# that none of these objects has a dynamic initialiser, which would run its ISA's instructions at
# start-up on any CPU.
function(shadecheck_add_isa_kernels target)
  cmake_parse_arguments(ARG "" "AREA" "SOURCES;LIBRARIES" ${ARGN})
  set(objects "")
  foreach(isa IN ITEMS sse2 sse4.2 avx2 avx512)
    string(REPLACE "." "" id "${isa}")
    add_library(${target}_${id} OBJECT ${ARG_SOURCES})
    target_compile_options(${target}_${id} PRIVATE ${SHADECHECK_KERNEL_FLAGS_${isa}} -fno-weak -w)
    target_link_libraries(${target}_${id} PRIVATE ${ARG_LIBRARIES} xsimd shadecheck::options)
    target_sources(${target} PRIVATE $<TARGET_OBJECTS:${target}_${id}>)
    list(APPEND objects "$<JOIN:$<TARGET_OBJECTS:${target}_${id}>,|>")
  endforeach()
  if(SHADECHECK_BUILD_TESTS)
    list(JOIN objects "|" joined)
    add_test(NAME ${ARG_AREA}.IsaKernels.ObjectsHaveNoStaticInitialisers
             COMMAND ${CMAKE_COMMAND} "-DOBJECTS=${joined}" -P ${PROJECT_SOURCE_DIR}/cmake/CheckNoStaticInitialisers.cmake)
    set_tests_properties(${ARG_AREA}.IsaKernels.ObjectsHaveNoStaticInitialisers PROPERTIES LABELS quick)
  endif()
endfunction()
