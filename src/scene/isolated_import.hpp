#pragma once
// Internal to the scene stage: load_model's Assimp part, in this process or in a child.
#include <filesystem>

#include "softgl/mesh.hpp"

namespace softgl::scene {

// Everything load_model does after the pre-screen (model_import.cpp): Assimp's read, softgl's
// repairs, post-processing and the conversion to meshes with their decoded textures. Throws
// softgl::Error like load_model.
Model read_with_assimp(const std::filesystem::path& path, const ImportOptions& options);

// read_with_assimp in a forked child process (ImportOptions::isolate, isolated_import.cpp):
// the same Model or the same softgl::Error, and in addition a softgl::Error where the child
// crashes, ends without a valid answer or outlives options.time_limit_seconds. Linux only.
//
// For tests only, the child reads the environment variable SOFTGL_TEST_IMPORT_CHILD_FAULT
// before it imports: "segv" and "abort" make it die of that signal, "hang" makes it sleep
// forever, "exit-silently" makes it exit 0 without an answer, "garbage" makes it answer with
// bytes that are not the format, "truncate" makes it send half of its real answer. Nothing
// else reads it; the parent process never does.
Model read_in_child(const std::filesystem::path& path, const ImportOptions& options);

}  // namespace softgl::scene
