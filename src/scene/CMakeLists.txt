find_package(JPEG REQUIRED)
softgl_stage(scene DEPS softgl_core softgl_texture assimp::assimp PkgConfig::SPNG JPEG::JPEG)

# The built-in scene's teapot is Newell's Bezier patch data, embedded in the binary so that
# `softgl render` with no model needs no outside file.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/data/newell_teapot.txt" SOFTGL_NEWELL_TEAPOT)
configure_file("${CMAKE_CURRENT_SOURCE_DIR}/data/newell_teapot_data.cpp.in"
               "${CMAKE_CURRENT_BINARY_DIR}/newell_teapot_data.cpp" @ONLY)
target_sources(softgl_scene PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/newell_teapot_data.cpp")
