#include "render_options.hpp"

#include <algorithm>
#include <iostream>

#include "cli_values.hpp"
#include "softgl/error.hpp"

namespace softgl::cli {

void add_import_options(CLI::App& cmd, ImportArguments& args) {
  cmd.add_option("--import-time-limit", args.time_limit_seconds,
                 "Seconds the model importer may take before it is stopped (0: no limit)")
      ->capture_default_str();
  cmd.add_flag("--no-isolate", args.no_isolate,
               "Import the model in this process, not in a child process (for debugging: a "
               "crash of the importer then ends softgl, and the limit does not apply)");
}

ImportOptions import_options(const ImportArguments& args) {
  if (!(args.time_limit_seconds >= 0.0 && args.time_limit_seconds <= 1e6)) {
    throw Error("--import-time-limit: must be 0 (no limit) or a number of seconds up to 1e6");
  }
  ImportOptions import;
  import.isolate = !args.no_isolate;
  import.time_limit_seconds = args.time_limit_seconds;
  return import;
}

void add_scene_options(CLI::App& cmd, SceneArguments& args, const std::string& size_help) {
  cmd.add_option("model", args.model,
                 "Model file (OBJ, STL, PLY, glTF/GLB, 3DS, ...); none: built-in scene");
  cmd.add_option("--size", args.size, size_help + " WxH, each side 1..16384")
      ->capture_default_str();
  cmd.add_option("--cull", args.cull, "Faces culled: back | front | both | none")
      ->capture_default_str();
  cmd.add_option("--specular", args.specular,
                 "Specular term: phong (the text's (R.V)^n) | blinn (OpenGL's (N.H)^n)")
      ->capture_default_str();
  cmd.add_option("--light", args.lights,
                 "Light in world coordinates, repeatable: point:X,Y,Z[:R,G,B] | dir:X,Y,Z[:R,G,B] "
                 "(dir: towards the light); default: a key and a fill light");
  cmd.add_option("--attenuation", args.attenuation,
                 "kc,kl,kq: attenuation 1/(kc + kl d + kq d^2) of every positional light, each "
                 ">= 0, not all 0; default: each light's own (1,0,0 for --light point:)");
  cmd.add_option("--camera", args.camera,
                 "Eye position X,Y,Z[:TX,TY,TZ] (looking at the model's centre or the target); "
                 "default: framing the model");
  cmd.add_option("--fov", args.fov, "Vertical field of view in degrees")->capture_default_str();
  cmd.add_option("--background", args.background, "Background colour R,G,B in [0,1] or #RRGGBB")
      ->capture_default_str();
  cmd.add_option("--material", args.material,
                 "ka,kd,ks,n: ambient, diffuse, specular factors of the model's colour and the "
                 "exponent n in [1,128]; default: the file's materials");
  cmd.add_option("--crease-angle", args.crease_angle,
                 "Model files without normals: faces meeting at more than DEG degrees keep "
                 "separate vertex normals (0..180; 180 averages all)")
      ->capture_default_str();
  cmd.add_option("--ambient", args.ambient,
                 "Ambient light R,G,B in [0,1] over the whole scene (GL_LIGHT_MODEL_AMBIENT, the "
                 "text's Ia); default: none");
  cmd.add_flag("--no-textures", args.no_textures,
               "Draw the materials' colours without their textures");
  cmd.add_option("--threads", args.threads,
                 "Threads to render with, 1..256 (the picture is the same for any count); "
                 "default: the machine's hardware threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd.add_option("--term", args.term,
                 "Lighting term drawn: all | ambient (emission + ambient) | diffuse | specular")
      ->capture_default_str();
  add_import_options(cmd, args.import);
}

namespace {

Camera camera_from(const CameraSpec& spec, const Bounds& bounds, float aspect, float fov) {
  const glm::vec3 target = spec.has_target ? spec.target : bounds.center();
  if (glm::length(spec.eye - target) == 0.0f) throw Error("--camera: the eye is at the target");
  Camera camera = frame_bounds(bounds, aspect, spec.eye - target, fov);
  camera.eye = spec.eye;
  camera.target = target;
  // Near and far hug the model's bounding sphere as seen from this eye.
  const float distance = glm::length(spec.eye - target);
  const float radius = std::max(bounds.radius(), 1e-6f);
  camera.z_near = std::max(distance - radius * 1.05f, distance * 1e-3f);
  camera.z_far = distance + radius * 1.05f;
  return camera;
}

}  // namespace

PreparedScene prepare_scene(const SceneArguments& args) {
  PreparedScene prepared;
  RenderOptions& options = prepared.options;
  std::tie(options.width, options.height) = parse_size(args.size);
  options.cull = parse_cull(args.cull);
  options.specular = parse_specular(args.specular);
  options.background = parse_color(args.background, "--background");
  for (const std::string& l : args.lights) options.lights.push_back(parse_light(l));
  if (!args.material.empty()) options.material = parse_material(args.material);
  if (!args.attenuation.empty()) options.attenuation = parse_attenuation(args.attenuation);
  options.term = parse_term(args.term);
  options.threads = args.threads;
  options.textures = !args.no_textures;
  if (!args.ambient.empty())
    options.ambient_light = glm::vec3(parse_color(args.ambient, "--ambient"));
  ImportOptions import = import_options(args.import);
  import.crease_angle_degrees = check_crease_angle(args.crease_angle);
  if (!(args.fov > 0.0f && args.fov < 180.0f)) {
    throw Error("--fov: must be between 0 and 180 degrees");
  }

  Scene& scene = prepared.scene;
  scene =
      args.model.empty() ? builtin_scene() : Scene{load_model(args.model, import), {}, false, {}};
  for (const std::string& warning : scene.model.warnings) {
    std::cerr << "softgl: warning: " << warning << "\n";
  }
  const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
  if (!args.camera.empty()) {
    options.camera = camera_from(parse_camera(args.camera), scene.model.bounds(), aspect, args.fov);
  } else if (args.fov != 40.0f) {
    options.camera = frame_bounds(scene.model.bounds(), aspect, {0.6f, 0.45f, 1.0f}, args.fov);
  }
  return prepared;
}

}  // namespace softgl::cli
