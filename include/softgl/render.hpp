#pragma once
// The modeling stage of the course text (slide 4): a scene of meshes, a camera and lights
// turned into draw calls for the pipeline. This is what `softgl render` runs.
#include <optional>
#include <vector>

#include "softgl/draw.hpp"
#include "softgl/framebuffer.hpp"
#include "softgl/scene.hpp"

namespace softgl {

// The course text's material constants (slides 40-45) applied to a mesh's own colour c:
// ambient = ka * c, diffuse = kd * c, specular = ks * white, exponent n in [1, 128].
struct MaterialFactors {
  float ka = 0.2f;
  float kd = 0.8f;
  float ks = 0.5f;
  float n = 32.0f;
};

// The material of a mesh whose file colour is `base` under `factors`.
Material apply_material_factors(const Material& base, const MaterialFactors& factors);

struct RenderOptions {
  int width = 1280;
  int height = 720;
  ShadingModel shading = ShadingModel::Gouraud;
  RasterMethod raster = RasterMethod::HalfSpace;  // --raster halfspace|scanline: same pixels
  // Teaching views (softgl render --show): count every fragment per pixel (overdraw), and
  // draw what culling removed in this colour instead of dropping it.
  bool count_fragments = false;
  std::optional<glm::vec4> show_culled_as;
  CullMode cull = CullMode::Back;
  SpecularModel specular = SpecularModel::Phong;  // the course text's (R.V)^n
  glm::vec4 background{0.08f, 0.09f, 0.11f, 1.0f};
  std::optional<Camera> camera;             // empty: the scene's camera, or one framing the model
  std::vector<SceneLight> lights;           // empty: the scene's lights, or default_lights()
  std::optional<MaterialFactors> material;  // replaces the file's material terms when given
  bool two_sided = true;  // light back faces with the flipped normal (open meshes look right)
  LightingTerm term = LightingTerm::All;  // render one term of the equation alone
  // GL_LIGHT_MODEL_AMBIENT, the text's I_a (slide 44): lights the ambient material everywhere.
  // Black by default: each light brings its own ambient instead.
  glm::vec3 ambient_light{0.0f};
  // kc, kl, kq for every positional light of the render (the lights above, the scene's or the
  // defaults); directional lights are never attenuated (GL 2.1 section 2.14.1).
  std::optional<glm::vec3> attenuation;
  int threads = 1;       // DrawExecution::threads: the picture is the same for every count
  bool textures = true;  // draw the meshes' textures (false: their materials' colours alone)
};

// The camera a render uses: options, then the scene's, then one framing the model's bounds.
Camera resolve_camera(const Scene& scene, const RenderOptions& options);

// Renders `scene` into a new framebuffer of options.width x options.height.
Framebuffer render_scene(const Scene& scene, const RenderOptions& options,
                         DrawStats* stats = nullptr);

}  // namespace softgl
