#pragma once
// The options that `softgl render`, `compare` and `sweep` share: which model, how it is
// viewed and lit, the size of one image. Registered once here so the three commands spell
// and check them the same way.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "softgl/pipeline.hpp"
#include "softgl/render.hpp"
#include "softgl/scene.hpp"

namespace softgl::cli {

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
