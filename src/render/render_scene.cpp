// Scene -> draw calls: one draw per mesh, with the camera's view and projection, the lights
// moved to eye coordinates (as glLight(GL_POSITION) does with the current modelview), and the
// mesh's material.
#include "softgl/render.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "softgl/pipeline.hpp"

namespace softgl {

Camera resolve_camera(const Scene& scene, const RenderOptions& options) {
  if (options.camera) return *options.camera;
  if (scene.has_camera) return scene.camera;
  const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
  return frame_bounds(scene.model.bounds(), aspect);
}

Material apply_material_factors(const Material& base, const MaterialFactors& factors) {
  Material m = base;
  const glm::vec3 color(base.diffuse);
  m.ambient = glm::vec4(factors.ka * color, base.diffuse.a);
  m.diffuse = glm::vec4(factors.kd * color, base.diffuse.a);
  m.specular = glm::vec4(glm::vec3(factors.ks), 1.0f);
  m.shininess = factors.n;
  return m;
}

namespace {

LightingState lighting_for(const Scene& scene, const RenderOptions& options, const Camera& camera,
                           const glm::mat4& view) {
  LightingState light;
  light.specular_model = options.specular;
  light.local_viewer = true;  // a camera has a position: the text's V points at the eye
  light.two_sided = options.two_sided;
  light.term = options.term;
  light.global_ambient = glm::vec4(options.ambient_light, 1.0f);
  std::vector<SceneLight> lights = options.lights;
  if (lights.empty()) lights = scene.lights;
  if (lights.empty()) lights = default_lights(camera);
  const std::size_t count = std::min<std::size_t>(lights.size(), kMaxLights);
  const glm::mat3 view_rotation(view);
  for (std::size_t i = 0; i < count; ++i) {
    Light l = lights[i].light;
    l.enabled = true;
    if (options.attenuation && l.position.w != 0.0f) {
      l.constant_attenuation = options.attenuation->x;
      l.linear_attenuation = options.attenuation->y;
      l.quadratic_attenuation = options.attenuation->z;
    }
    l.position = view * l.position;  // w = 0 directions rotate, w = 1 positions move too
    l.spot_direction = view_rotation * l.spot_direction;
    light.lights[i] = l;
  }
  return light;
}

}  // namespace

Framebuffer render_scene(const Scene& scene, const RenderOptions& options, DrawStats* stats) {
  Framebuffer target(options.width, options.height);
  target.clear_color(options.background);
  target.clear_depth(1.0f);

  const Camera camera = resolve_camera(scene, options);
  const glm::mat4 view = camera.view();
  DrawState state;
  state.modelview = view;
  state.projection =
      camera.projection(static_cast<float>(options.width) / static_cast<float>(options.height));
  state.viewport = Viewport{0, 0, options.width, options.height};
  state.depth_test = true;
  state.cull = options.cull;
  state.shading = options.shading;
  state.raster = options.raster;
  state.show_culled_as = options.show_culled_as;
  if (options.count_fragments) target.enable_fragment_counts();
  state.lighting = true;
  state.normalize = true;
  state.light = lighting_for(scene, options, camera, view);

  DrawStats total;
  for (const Mesh& mesh : scene.model.meshes) {
    if (mesh.indices.empty()) continue;
    state.light.front =
        options.material ? apply_material_factors(mesh.material, *options.material) : mesh.material;
    state.light.back = state.light.front;
    // Per-vertex colours of the file (e.g. PLY) drive the ambient and diffuse material.
    state.light.color_material = !mesh.colors.empty() && !options.material;

    DrawCall call;
    call.primitive = PrimitiveType::Triangles;
    call.state = &state;
    call.vertices.positions = {&mesh.positions[0].x, 3, sizeof(glm::vec3), mesh.positions.size()};
    if (!mesh.normals.empty()) {
      call.vertices.normals = {&mesh.normals[0].x, 3, sizeof(glm::vec3), mesh.normals.size()};
    }
    if (!mesh.colors.empty()) {
      call.vertices.colors = {&mesh.colors[0].x, 4, sizeof(glm::vec4), mesh.colors.size()};
    }
    // The material's texture, as GL_MODULATE applies it to the lit colour (GL 2.1 table 3.22).
    state.texture = TextureState{};
    if (mesh.texture && mesh.texcoords.size() == mesh.positions.size() && options.textures) {
      state.texture.texture = mesh.texture.get();
      call.vertices.texcoords = {&mesh.texcoords[0].x, 2, sizeof(glm::vec2), mesh.texcoords.size()};
    }
    call.vertices.indices = mesh.indices;
    DrawStats s;
    draw(call, target, &s, DrawExecution{options.threads});
    total += s;
  }
  if (stats) *stats = total;
  return target;
}

}  // namespace softgl
