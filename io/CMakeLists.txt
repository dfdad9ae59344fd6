# The mechanisms every layer shares: files that survive interruption (the atomic write and the
# signal deferral around it), reading a file whole, the checked JSON reader, exit codes, command
# lines quoted for the shell. Uses nothing else of the project, so every layer can use it.
add_library(shadecheck_io STATIC
  atomic_file.cpp
  deferred_termination.cpp
  child_process.cpp
  exit_status.cpp
  json_duplicate_keys.cpp
  json_reader.cpp
  read_file.cpp)
add_library(shadecheck::io ALIAS shadecheck_io)
target_link_libraries(shadecheck_io PUBLIC shadecheck::options nlohmann_json::nlohmann_json)

if(SHADECHECK_BUILD_TESTS)
  shadecheck_add_gtest(io_test AREA io SOURCES atomic_file_test.cpp command_line_test.cpp exit_status_test.cpp
    child_process_test.cpp json_duplicate_keys_test.cpp json_reader_test.cpp read_file_test.cpp printable_text_test.cpp
    LIBRARIES shadecheck::io)
endif()
