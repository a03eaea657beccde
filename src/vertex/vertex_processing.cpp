#include "vertex/vertex_processing.hpp"

#include <cmath>
#include <glm/gtc/matrix_inverse.hpp>

#include "softgl/error.hpp"
#include "vertex/vertex_lanes.hpp"

namespace softgl::vertex {

VertexTransforms make_transforms(const DrawState& state) {
  VertexTransforms t;
  t.modelview = state.modelview;
  t.modelview_projection = state.projection * state.modelview;
  t.normal_matrix = glm::inverseTranspose(glm::mat3(state.modelview));
  return t;
}

ClipVertex process_vertex(const DrawState& state, const VertexTransforms& transforms,
                          const VertexStream& stream, std::size_t index) {
  const glm::vec4 object = stream.positions.fetch(index);
  const glm::vec4 color = stream.colors.empty() ? stream.current_color : stream.colors.fetch(index);
  const glm::vec3 normal =
      stream.normals.empty() ? stream.current_normal : glm::vec3(stream.normals.fetch(index));

  ClipVertex out;
  const glm::vec4 eye = transforms.modelview * object;
  out.clip = transforms.modelview_projection * object;
  out.varyings.eye_position = glm::vec3(eye) / (eye.w != 0.0f ? eye.w : 1.0f);
  glm::vec3 eye_normal = transforms.normal_matrix * normal;
  if (state.normalize) {
    const float length = glm::length(eye_normal);
    if (length > 0.0f) eye_normal /= length;
  }
  out.varyings.eye_normal = eye_normal;
  out.varyings.texcoord =
      state.texture_matrix *
      (stream.texcoords.empty() ? stream.current_texcoord : stream.texcoords.fetch(index));

  if (!state.lighting || state.shading == ShadingModel::Phong) {
    // No lighting here: either none at all (the colour is the vertex colour) or it happens per
    // fragment, which needs the vertex colour for colour material.
    out.varyings.front_color = color;
    out.varyings.back_color = color;
    return out;
  }
  // Flat and Gouraud: the lighting equation at the vertex (flat then uses the provoking
  // vertex's result for the whole primitive).
  SurfacePoint point{out.varyings.eye_position, eye_normal, color};
  if (state.light.separate_specular) {  // GL_SEPARATE_SPECULAR_COLOR: primary + secondary
    const SeparateColors front = evaluate_lighting_separate(state.light, state.light.front, point);
    out.varyings.front_color = front.primary;
    out.varyings.front_secondary = front.secondary;
    if (state.light.two_sided) {
      point.normal = -eye_normal;
      const SeparateColors back = evaluate_lighting_separate(state.light, state.light.back, point);
      out.varyings.back_color = back.primary;
      out.varyings.back_secondary = back.secondary;
    } else {
      out.varyings.back_color = front.primary;
      out.varyings.back_secondary = front.secondary;
    }
    return out;
  }
  out.varyings.front_color = evaluate_lighting(state.light, state.light.front, point);
  if (state.light.two_sided) {
    point.normal = -eye_normal;  // back faces are lit with the flipped normal and back material
    out.varyings.back_color = evaluate_lighting(state.light, state.light.back, point);
  } else {
    out.varyings.back_color = out.varyings.front_color;
  }
  return out;
}

void process_vertices(const DrawState& state, const VertexStream& stream, std::size_t count,
                      std::vector<ClipVertex>& out) {
  out.resize(count);
  VertexProcessor(state).process(stream, 0, count, out.data());
}

VertexProcessor::VertexProcessor(const DrawState& state)
    : state_(state), transforms_(make_transforms(state)) {
  if (!state.lighting || state.shading == ShadingModel::Phong) {
    path_ = Path::LanesUnlit;
  } else if (!state.light.separate_specular &&
             shade::make_lighting_constants(state.light, lighting_)) {
    path_ = Path::LanesLit;
  }
}

void screen_vertex(const ScreenMapping& mapping, const ClipVertex& vertex, clip::VertexCodes& code,
                   WindowVertex& window) {
  const glm::vec4& c = vertex.clip;
  code.valid = std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w);
  code.view_volume = clip::compute_outcode(c);
  code.guard_band = clip::compute_outcode(c, mapping.planes);
  code.user = clip::compute_user_outcode(c, mapping.planes);
  code.windowed = code.valid && code.guard_band == 0 &&
                  to_window(mapping.viewport, vertex, window) &&
                  std::abs(window.xy.x) <= mapping.max_window_coordinate &&
                  std::abs(window.xy.y) <= mapping.max_window_coordinate;
}

void VertexProcessor::process(const VertexStream& stream, std::size_t begin, std::size_t end,
                              ClipVertex* out, const ScreenOutputs& screen) const {
  switch (path_) {
    case Path::LanesUnlit:
      process_vertices_lanes(state_, transforms_, nullptr, stream, begin, end, out, screen);
      return;
    case Path::LanesLit:
      process_vertices_lanes(state_, transforms_, &lighting_, stream, begin, end, out, screen);
      return;
    case Path::PerVertex:
      break;
  }
  if (out == nullptr) throw Error("vertex processing: window vertices alone need the SIMD loop");
  for (std::size_t i = begin; i < end; ++i) {
    out[i] = process_vertex(state_, transforms_, stream, i);
    if (screen.mapping != nullptr) {
      screen_vertex(*screen.mapping, out[i], screen.codes[i - screen.first],
                    screen.window[i - screen.first]);
    }
  }
}

}  // namespace softgl::vertex
