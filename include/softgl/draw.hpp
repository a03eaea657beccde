#pragma once
// One draw is a value: a snapshot of the state that governs it, a vertex stream and a
// primitive type. The GL layer and the CLI both build one and hand it to softgl::draw(); the
// pipeline never reads any other state (docs/ARCHITECTURE.md).
#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <span>

#include "softgl/lighting.hpp"
#include "softgl/rect.hpp"
#include "softgl/texture.hpp"

namespace softgl {

// The ten primitive types of glBegin (GL 2.1 section 2.6.1), with the values of their GL
// enums (GL_POINTS 0 ... GL_POLYGON 9): the GL layer casts the mode straight to this type.
// Note GL's order: GL_LINE_LOOP (2) comes before GL_LINE_STRIP (3).
enum class PrimitiveType {
  Points = 0,
  Lines = 1,
  LineLoop = 2,
  LineStrip = 3,
  Triangles = 4,
  TriangleStrip = 5,
  TriangleFan = 6,
  Quads = 7,
  QuadStrip = 8,
  Polygon = 9,
};

// The course text's three shading models (slides 46-50).
enum class ShadingModel {
  Flat,     // one colour per primitive, from its provoking vertex
  Gouraud,  // lighting at the vertices, colours interpolated
  Phong,    // normals interpolated and renormalised, lighting per fragment
};

// Which algorithm finds the pixels a triangle covers. Both give the same pixels.
enum class RasterMethod {
  HalfSpace,  // edge functions over the bounding box: the production path
  Scanline,   // the course text's edge table and active edge table (slides 22-28)
};

enum class CullMode { None, Back, Front, FrontAndBack };  // glCullFace (+ disabled)
enum class PolygonMode { Fill, Line, Point };             // glPolygonMode
enum class FrontFace { CCW, CW };                         // glFrontFace
// GL's eight comparison functions, used by glDepthFunc and glAlphaFunc alike.
enum class DepthFunc { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

// glBlendFunc's factors (GL 2.1 table 4.2).
enum class BlendFactor {
  Zero,
  One,
  SrcColor,
  OneMinusSrcColor,
  DstColor,
  OneMinusDstColor,
  SrcAlpha,
  OneMinusSrcAlpha,
  DstAlpha,
  OneMinusDstAlpha,
  SrcAlphaSaturate,
  ConstantColor,  // the constant-colour factors of the imaging subset read DrawState::blend_color
  OneMinusConstantColor,
  ConstantAlpha,
  OneMinusConstantAlpha,
};

// glBlendEquation (GL 2.1 section 4.1.8): how the two scaled colours combine. Min and Max
// ignore the factors.
enum class BlendEquation { Add, Subtract, ReverseSubtract, Min, Max };

// Fog (GL 2.1 section 3.10): the fragment's colour is blended towards `color` by the factor f
// of its fog coordinate c: linear f = (end - c) / (end - start), exp f = e^(-density c), exp2
// f = e^(-(density c)^2), f clamped to [0, 1], C = f C_fragment + (1 - f) C_fog (alpha kept).
enum class FogMode { Linear, Exp, Exp2 };
struct FogState {
  bool enabled = false;
  FogMode mode = FogMode::Exp;
  float density = 1.0f;
  float start = 0.0f;
  float end = 1.0f;
  glm::vec4 color{0.0f};
  // GL_FRAGMENT_DEPTH: c is the fragment's eye distance |z_eye|, interpolated; otherwise c is
  // `coordinate` (glFogCoord's current value) for every fragment.
  bool from_fragment_depth = true;
  float coordinate = 0.0f;
};

struct Viewport {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

// A read-only view of `count` float vectors of `size` components (1..4), `stride` bytes apart
// (0: tightly packed). Missing components read as GL's defaults (0, 0, 0, 1).
struct AttributeArray {
  const float* data = nullptr;
  int size = 0;
  std::size_t stride = 0;
  std::size_t count = 0;

  bool empty() const { return data == nullptr || count == 0; }
  glm::vec4 fetch(std::size_t index) const {
    const std::size_t step = stride ? stride : sizeof(float) * static_cast<std::size_t>(size);
    const float* p =
        reinterpret_cast<const float*>(reinterpret_cast<const std::byte*>(data) + index * step);
    glm::vec4 v(0.0f, 0.0f, 0.0f, 1.0f);
    for (int c = 0; c < size; ++c) v[c] = p[c];
    return v;
  }
};

// The vertices of one draw. Attributes that are empty take the "current" value, as in GL
// immediate mode. Without indices, vertices 0..vertex_count-1 are drawn in order.
struct VertexStream {
  AttributeArray positions;  // object coordinates
  AttributeArray normals;
  AttributeArray colors;
  AttributeArray texcoords;
  std::span<const std::uint32_t> indices;
  std::size_t vertex_count = 0;  // vertices drawn when `indices` is empty
  glm::vec3 current_normal{0.0f, 0.0f, 1.0f};
  glm::vec4 current_color{1.0f};
  glm::vec4 current_texcoord{0.0f, 0.0f, 0.0f, 1.0f};
};

// Everything that decides how a draw is turned into pixels.
struct DrawState {
  glm::mat4 modelview{1.0f};
  glm::mat4 projection{1.0f};
  Viewport viewport{};
  float depth_range_near = 0.0f;  // glDepthRange, clamped to [0, 1]
  float depth_range_far = 1.0f;
  std::optional<PixelRect> scissor;
  // glClipPlane (GL 2.1 section 2.12): up to 8 planes in eye coordinates; an eye-space point
  // p is kept where dot(plane, p) >= 0. Bit i of clip_planes_enabled turns plane i on.
  std::array<glm::vec4, 8> clip_planes{};
  std::uint8_t clip_planes_enabled = 0;

  bool depth_test = false;
  bool depth_write = true;
  DepthFunc depth_func = DepthFunc::Less;

  CullMode cull = CullMode::None;
  FrontFace front_face = FrontFace::CCW;
  PolygonMode polygon_mode_front = PolygonMode::Fill;
  PolygonMode polygon_mode_back = PolygonMode::Fill;

  ShadingModel shading = ShadingModel::Gouraud;
  RasterMethod raster = RasterMethod::HalfSpace;
  bool lighting = false;
  bool normalize = false;  // GL_NORMALIZE: renormalise eye-space normals
  LightingState light{};

  glm::bvec4 color_mask{true};  // glColorMask
  float point_size = 1.0f;
  float line_width = 1.0f;  // non-antialiased wide lines (GL 2.1 section 3.4.2)

  // Per-fragment operations in GL's order (GL 2.1 chapter 4.1): alpha test, depth test,
  // blending. With the alpha test on, shading happens before the depth test.
  bool alpha_test = false;
  DepthFunc alpha_func = DepthFunc::Always;
  float alpha_ref = 0.0f;  // clamped to [0, 1]
  bool blend = false;
  BlendFactor blend_src = BlendFactor::One;
  BlendFactor blend_dst = BlendFactor::Zero;
  BlendEquation blend_equation = BlendEquation::Add;
  glm::vec4 blend_color{0.0f};  // glBlendColor, clamped to [0, 1]

  FogState fog{};

  // Texturing (GL 2.1 sections 3.8, 3.13): applied to the shaded colour before fog; texture
  // coordinates are transformed by texture_matrix at the vertices (section 2.11.2).
  TextureState texture{};
  glm::mat4 texture_matrix{1.0f};

  // glPolygonOffset with GL_POLYGON_OFFSET_FILL (GL 2.1 section 3.5.5): filled triangles'
  // depth moves by factor * max|dz/dx|, |dz/dy| + units * r, r the smallest resolvable
  // difference of a depth buffer of depth_bits bits.
  bool polygon_offset_fill = false;
  float polygon_offset_factor = 0.0f;
  float polygon_offset_units = 0.0f;
  int depth_bits = 24;

  // A teaching aid, not GL: triangles that culling removes are drawn in this flat colour
  // (through the depth test) instead of being dropped, so a learner sees what culling did.
  std::optional<glm::vec4> show_culled_as;
};

struct DrawCall {
  PrimitiveType primitive = PrimitiveType::Triangles;
  VertexStream vertices;
  const DrawState* state = nullptr;
};

// Counters of what each stage did; filled by softgl::draw() when asked for.
struct DrawStats {
  std::uint64_t vertices_processed = 0;
  std::uint64_t primitives_assembled = 0;
  std::uint64_t primitives_trivially_accepted = 0;
  std::uint64_t primitives_trivially_rejected = 0;
  std::uint64_t primitives_clipped = 0;
  std::uint64_t clip_intersections = 0;
  std::uint64_t triangles_culled = 0;
  std::uint64_t triangles_rasterized = 0;
  std::uint64_t fragments_generated = 0;
  std::uint64_t fragments_passed_depth = 0;

  DrawStats& operator+=(const DrawStats& o) {
    vertices_processed += o.vertices_processed;
    primitives_assembled += o.primitives_assembled;
    primitives_trivially_accepted += o.primitives_trivially_accepted;
    primitives_trivially_rejected += o.primitives_trivially_rejected;
    primitives_clipped += o.primitives_clipped;
    clip_intersections += o.clip_intersections;
    triangles_culled += o.triangles_culled;
    triangles_rasterized += o.triangles_rasterized;
    fragments_generated += o.fragments_generated;
    fragments_passed_depth += o.fragments_passed_depth;
    return *this;
  }
};

}  // namespace softgl
