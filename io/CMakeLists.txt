# Files that survive interruption: the atomic write (temporary file + rename) and the signal
# deferral around it; command lines quoted for the shell (header only). Uses nothing else of the project, so every writer (render, measured, report,
# cli, bench) can use it without breaking the dependency rule.
add_library(shadecheck_io STATIC
  atomic_file.cpp
  deferred_termination.cpp
  exit_status.cpp
  json_duplicate_keys.cpp
  read_file.cpp)
add_library(shadecheck::io ALIAS shadecheck_io)
target_link_libraries(shadecheck_io PUBLIC shadecheck::options PRIVATE nlohmann_json::nlohmann_json)

if(SHADECHECK_BUILD_TESTS)
  shadecheck_add_gtest(io_test AREA io SOURCES atomic_file_test.cpp command_line_test.cpp exit_status_test.cpp
    json_duplicate_keys_test.cpp read_file_test.cpp
    LIBRARIES shadecheck::io)
endif()
