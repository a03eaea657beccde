// One GL draw as a value: the context's state snapshot turned into a softgl::DrawState, the
// batch's vertices into a VertexStream, and both handed to softgl::draw (docs/ARCHITECTURE.md).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "gl/context.hpp"
#include "softgl/error.hpp"
#include "softgl/pipeline.hpp"

namespace softgl::gl {

namespace {

// SOFTGL_THREADS: the threads every draw of the process may use (1..256; unset or empty: the
// machine's hardware threads). Read once; a value that is not such a number is reported on
// stderr once and the default is used, since a library cannot fail a program over it.
int thread_count() {
  static const int count = [] {
    const char* value = std::getenv("SOFTGL_THREADS");
    if (value == nullptr || *value == '\0') return hardware_thread_count();
    char* end = nullptr;
    const long n = std::strtol(value, &end, 10);
    if (*end != '\0' || n < 1 || n > 256) {
      std::fprintf(stderr, "softgl: SOFTGL_THREADS='%s' is not a thread count 1..256; using %d\n",
                   value, hardware_thread_count());
      return hardware_thread_count();
    }
    return static_cast<int>(n);
  }();
  return count;
}

// glPolygonMode's values (validated when set) as the pipeline's (GL 2.1 section 3.5.4).
PolygonMode polygon_mode_of(GLenum mode) {
  switch (mode) {
    case GL_POINT:
      return PolygonMode::Point;
    case GL_LINE:
      return PolygonMode::Line;
    default:
      return PolygonMode::Fill;
  }
}

CullMode cull_mode_of(const Context& c) {
  if (!c.cull_face) return CullMode::None;
  return c.cull_mode == GL_FRONT  ? CullMode::Front
         : c.cull_mode == GL_BACK ? CullMode::Back
                                  : CullMode::FrontAndBack;
}

DepthFunc depth_func_of(GLenum f) {
  return static_cast<DepthFunc>(f - GL_NEVER);
}

ShadingModel shading_of(GLenum model) {
  return model == GL_FLAT        ? ShadingModel::Flat
         : model == GL_PHONG_WIN ? ShadingModel::Phong
                                 : ShadingModel::Gouraud;
}

BlendFactor blend_factor_of(GLenum f) {
  switch (f) {
    case GL_ZERO:
      return BlendFactor::Zero;
    case GL_SRC_COLOR:
      return BlendFactor::SrcColor;
    case GL_ONE_MINUS_SRC_COLOR:
      return BlendFactor::OneMinusSrcColor;
    case GL_DST_COLOR:
      return BlendFactor::DstColor;
    case GL_ONE_MINUS_DST_COLOR:
      return BlendFactor::OneMinusDstColor;
    case GL_SRC_ALPHA:
      return BlendFactor::SrcAlpha;
    case GL_ONE_MINUS_SRC_ALPHA:
      return BlendFactor::OneMinusSrcAlpha;
    case GL_DST_ALPHA:
      return BlendFactor::DstAlpha;
    case GL_ONE_MINUS_DST_ALPHA:
      return BlendFactor::OneMinusDstAlpha;
    case GL_SRC_ALPHA_SATURATE:
      return BlendFactor::SrcAlphaSaturate;
    case GL_CONSTANT_COLOR:
      return BlendFactor::ConstantColor;
    case GL_ONE_MINUS_CONSTANT_COLOR:
      return BlendFactor::OneMinusConstantColor;
    case GL_CONSTANT_ALPHA:
      return BlendFactor::ConstantAlpha;
    case GL_ONE_MINUS_CONSTANT_ALPHA:
      return BlendFactor::OneMinusConstantAlpha;
    default:
      return BlendFactor::One;
  }
}

BlendEquation blend_equation_of(GLenum mode) {
  switch (mode) {
    case GL_FUNC_SUBTRACT:
      return BlendEquation::Subtract;
    case GL_FUNC_REVERSE_SUBTRACT:
      return BlendEquation::ReverseSubtract;
    case GL_MIN:
      return BlendEquation::Min;
    case GL_MAX:
      return BlendEquation::Max;
    default:
      return BlendEquation::Add;
  }
}

DrawState make_state(const Context& c, const Framebuffer& target) {
  DrawState s;
  s.modelview = c.matrices.top(GL_MODELVIEW);
  s.projection = c.matrices.top(GL_PROJECTION);
  s.viewport = {c.viewport[0], c.viewport[1], c.viewport[2], c.viewport[3]};
  s.depth_range_near = static_cast<float>(c.depth_near);
  s.depth_range_far = static_cast<float>(c.depth_far);
  if (c.scissor_test) {
    s.scissor = c.scissor_rect();
  }
  // Section 4.1.5: with no depth buffer the depth test always passes and nothing is written.
  s.depth_test = c.depth_test && c.depth_bits() > 0;
  s.depth_write = c.depth_mask;
  s.depth_func = depth_func_of(c.depth_func);
  s.cull = cull_mode_of(c);
  s.front_face = c.front_face == GL_CW ? FrontFace::CW : FrontFace::CCW;
  s.shading = shading_of(c.shade_model);
  s.lighting = c.lighting;
  // GL_RESCALE_NORMAL (section 2.11.3) scales by the modelview's uniform scale; for the unit
  // normals it is meant for that equals renormalising, which is what the pipeline offers.
  s.normalize = c.normalize || c.rescale_normal;
  s.light = c.light;
  for (int i = 0; i < kMaxLights; ++i) s.light.lights[i].enabled = c.light_enabled[i];
  s.light.color_material = c.color_material;
  switch (c.color_material_mode) {
    case GL_AMBIENT:
      s.light.color_material_mode = ColorMaterialMode::Ambient;
      break;
    case GL_DIFFUSE:
      s.light.color_material_mode = ColorMaterialMode::Diffuse;
      break;
    case GL_SPECULAR:
      s.light.color_material_mode = ColorMaterialMode::Specular;
      break;
    case GL_EMISSION:
      s.light.color_material_mode = ColorMaterialMode::Emission;
      break;
    default:
      s.light.color_material_mode = ColorMaterialMode::AmbientAndDiffuse;
      break;
  }
  s.color_mask = c.color_mask;
  // Rasterised widths and sizes are clamped to the implementation's range (GL 2.1 sections
  // 3.3, 3.4.2; GL_ALIASED_*_RANGE), Mesa's 1..255; glGet still returns what was asked.
  s.point_size = std::min(c.point_size, kMaxPointSize);
  // Per-fragment operations and rasterization state of the pipeline (GL 2.1 3.4.2, 3.5.5, 4.1).
  s.line_width = std::min(c.line_width, kMaxLineWidth);
  s.alpha_test = c.alpha_test;
  s.alpha_func = depth_func_of(c.alpha_func);
  s.alpha_ref = c.alpha_ref;
  s.blend = c.blend;
  s.blend_src = blend_factor_of(c.blend_src);
  s.blend_dst = blend_factor_of(c.blend_dst);
  s.blend_equation = blend_equation_of(c.blend_equation);
  s.blend_color = c.blend_color;
  if (c.draw_buffer == GL_NONE) s.color_mask = glm::bvec4(false);  // section 4.2.1
  for (int i = 0; i < kMaxClipPlanes; ++i) {
    s.clip_planes[i] = c.clip_planes[i];
    if (c.clip_plane_enabled[i]) s.clip_planes_enabled |= static_cast<std::uint8_t>(1u << i);
  }
  // Section 3.8.15: a 2D texture that is enabled and complete; GL_TEXTURE_1D is stored, not
  // drawn (no glTexImage1D), and an incomplete texture leaves fragments untextured.
  if (c.texture_2d) {
    TextureObject& t = *const_cast<Context&>(c).bound_texture(GL_TEXTURE_2D);
    if (t.texture.complete()) s.texture.texture = &t.texture;
  }
  switch (c.tex_env_mode) {
    case GL_REPLACE:
      s.texture.env_mode = TextureEnvMode::Replace;
      break;
    case GL_DECAL:
      s.texture.env_mode = TextureEnvMode::Decal;
      break;
    case GL_BLEND:
      s.texture.env_mode = TextureEnvMode::Blend;
      break;
    case GL_ADD:
      s.texture.env_mode = TextureEnvMode::Add;
      break;
    default:
      s.texture.env_mode = TextureEnvMode::Modulate;
  }
  s.texture.env_color = c.tex_env_color;
  s.texture_matrix = c.matrices.top(GL_TEXTURE);
  s.fog.enabled = c.fog;
  s.fog.mode = c.fog_mode == GL_LINEAR ? FogMode::Linear
               : c.fog_mode == GL_EXP2 ? FogMode::Exp2
                                       : FogMode::Exp;
  s.fog.density = c.fog_density;
  s.fog.start = c.fog_start;
  s.fog.end = c.fog_end;
  s.fog.color = c.fog_color;
  // glFogCoord is not offered, so the current fog coordinate keeps its initial 0.
  s.fog.from_fragment_depth = c.fog_coord_src == GL_FRAGMENT_DEPTH;
  s.fog.coordinate = 0.0f;
  s.polygon_offset_fill = c.polygon_offset_fill;
  s.polygon_offset_factor = c.polygon_offset_factor;
  s.polygon_offset_units = c.polygon_offset_units;
  s.depth_bits = c.depth_bits();
  s.polygon_mode_front = polygon_mode_of(c.polygon_mode_front);
  s.polygon_mode_back = polygon_mode_of(c.polygon_mode_back);
  (void)target;
  return s;
}

}  // namespace

void Context::draw_batch(PrimitiveType type, const VertexBatch& batch) {
  if (batch.positions.empty()) return;
  VertexStream stream;
  const std::size_t n = batch.positions.size();
  stream.positions = {&batch.positions[0].x, 4, 0, n};
  stream.normals = {&batch.normals[0].x, 3, 0, n};
  stream.colors = {&batch.colors[0].x, 4, 0, n};
  stream.texcoords = {&batch.texcoords[0].x, 4, 0, n};
  stream.vertex_count = n;
  stream.indices = batch.indices;
  draw_stream(type, stream);
}

void Context::draw_stream(PrimitiveType type, const VertexStream& stream) {
  if (!bound() || stream.positions.empty()) return;
  if (viewport[2] <= 0 || viewport[3] <= 0) return;
  const DrawState state = make_state(*this, framebuffer());
  DrawCall call;
  call.primitive = type;
  call.state = &state;
  call.vertices = stream;
  try {
    softgl::draw(call, framebuffer(), nullptr, DrawExecution{thread_count()});
  } catch (const softgl::Error&) {
    // The only malformed call this layer can build: a viewport origin beyond the pipeline's
    // +-32768 (raster/fixed_point.hpp). With sizes clamped to 16384 such a viewport lies wholly
    // outside any window, so drawing nothing is exactly what GL draws.
  } catch (const std::bad_alloc&) {
    error(GL_OUT_OF_MEMORY);  // section 2.5: the command has no effect beyond the error
  }
}

}  // namespace softgl::gl
