#pragma once
// The options that `softgl render`, `compare` and `sweep` share: which model, how it is
// viewed and lit, the size of one image. Registered once here so the three commands spell
// and check them the same way.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "softgl/mesh.hpp"
#include "softgl/pipeline.hpp"
#include "softgl/render.hpp"
#include "softgl/scene.hpp"

namespace softgl::cli {

// How the commands that read a model file import it: Assimp in a child process, so that a
// crash or hang of Assimp on a hostile file is one error line and exit code 1
// (ImportOptions::isolate, docs/ROBUSTNESS.md).
struct ImportArguments {
  double time_limit_seconds = 60.0;  // 0: none
  bool no_isolate = false;           // for debugging Assimp in this process
};

// Adds --import-time-limit and --no-isolate to `command`.
void add_import_options(CLI::App& command, ImportArguments& args);

// The ImportOptions those arguments ask for; softgl::Error naming the option for a bad value.
ImportOptions import_options(const ImportArguments& args);

struct SceneArguments {
  std::string model;
  std::string size;  // each command sets its own default before registering
  std::string cull = "back";
  std::string specular = "phong";
  std::vector<std::string> lights;
  std::string camera;
  float fov = 40.0f;
  std::string background = "#14171c";
  std::string material;
  std::string attenuation;
  float crease_angle = 180.0f;
  std::string term = "all";
  int threads = hardware_thread_count();
  bool no_textures = false;
  std::string ambient;  // empty: no global ambient light
  ImportArguments import;
};

// Adds the model argument and the shared options to `command`; `size_help` says what --size
// measures (the image, or one tile of a picture).
void add_scene_options(CLI::App& command, SceneArguments& args, const std::string& size_help);

struct PreparedScene {
  Scene scene;
  RenderOptions options;  // shading left at its default: each command chooses
};

// Checks every value (softgl::Error naming the option), then loads the model (or builds the
// built-in scene), printing its import warnings on stderr, and resolves --camera and --fov.
PreparedScene prepare_scene(const SceneArguments& args);

}  // namespace softgl::cli
