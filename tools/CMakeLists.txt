# The executables that are not the shadecheck command, outside the libraries, so that no library
# folder holds a main that pulls in a layer above it.

# The reference tool: export a scene to POV-Ray SDL, render it, compare with a reference (the
# render, compare and report commands run it as a child process: OpenImageIO's start-up stays out
# of the command).
add_executable(shadecheck_scene scene_tool.cpp)
target_link_libraries(shadecheck_scene PRIVATE shadecheck::render_io shadecheck::report shadecheck::options)
