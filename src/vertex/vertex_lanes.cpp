// process_vertices_lanes (vertex_lanes.hpp), once per SIMD target through Highway's
// foreach_target, the best one picked at run time (HWY_DYNAMIC_DISPATCH). Attributes are
// gathered into one vector per component (structure of arrays), transformed and lit a few
// vectors at a time, and written back as ClipVertex records.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "vertex/vertex_lanes.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <cstdint>
#include <cstring>

#include "core/cache_lines.hpp"
#include "shade/lighting_lanes-inl.hpp"
#include "vertex/vertex_lanes.hpp"

HWY_BEFORE_NAMESPACE();
namespace softgl::vertex::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
namespace lanes = softgl::shade::HWY_NAMESPACE;
using lanes::Vec3Lanes;

using FloatTag = hn::ScalableTag<float>;
using FloatVec = hn::Vec<FloatTag>;
using FloatMask = hn::Mask<FloatTag>;
using Int32Tag = hn::Rebind<std::int32_t, FloatTag>;
using Int32Vec = hn::Vec<Int32Tag>;
constexpr std::size_t kMaxLanes = HWY_MAX_BYTES / sizeof(float);
// The interleaved results are copied into glm vectors byte for byte.
static_assert(sizeof(glm::vec4) == 4 * sizeof(float) && sizeof(glm::vec3) == 3 * sizeof(float));

// Asks for the cache lines kPrefetchDistance bytes past the `count` floats at `p`, which a
// packed attribute array's loads reach a few vectors later. The hardware's own prefetch
// falls behind these streams (tiny_1m Gouraud, 1920x1080, fastest of 10 frames, 3
// interleaved runs: 1 thread 40.0-40.3 -> 37.8-38.4 ms, 2 threads 20.3-20.4 -> 19.2-19.3;
// 2048 and 4096 bytes ahead measured the same as 1024). A prefetch past the array's end is
// harmless: it is a hint and never faults (the address is made as an integer: a pointer
// past the array's end may not be formed).
constexpr std::size_t kPrefetchDistance = 1024;

HWY_INLINE void prefetch_ahead(const float* p, std::size_t count) {
  const std::uintptr_t ahead = reinterpret_cast<std::uintptr_t>(p) + kPrefetchDistance;
  for (std::size_t b = 0; b < count * sizeof(float); b += 64) {
    __builtin_prefetch(reinterpret_cast<const void*>(ahead + b));
  }
}

// Components of `array` for vertices first..first+n-1, one vector per component; lanes past
// n, and every lane of an empty array, take `fallback` (GL's current value).
HWY_INLINE void gather(const AttributeArray& array, const glm::vec4& fallback, std::size_t first,
                       std::size_t n, FloatVec out[4]) {
  const FloatTag df;
  if (array.empty()) {
    for (int c = 0; c < 4; ++c) out[c] = hn::Set(df, fallback[c]);
    return;
  }
  const std::size_t lanes_total = hn::Lanes(df);
  // A whole vector of tightly packed 3- or 4-component vertices: one interleaved load of all
  // their components instead of a scalar fetch per lane and component (tiny_1m, packed xyz
  // positions and normals, one thread, callgrind: 198 -> 115 instructions a vertex).
  const std::size_t packed = sizeof(float) * static_cast<std::size_t>(array.size);
  if (n == lanes_total && first + n <= array.count &&
      (array.stride == 0 || array.stride == packed)) {
    const float* p = array.data + first * static_cast<std::size_t>(array.size);
    if (array.size == 3) {
      prefetch_ahead(p, 3 * lanes_total);
      hn::LoadInterleaved3(df, p, out[0], out[1], out[2]);
      out[3] = hn::Set(df, 1.0f);  // fetch's w of a 3-component attribute
      return;
    }
    if (array.size == 4) {
      prefetch_ahead(p, 4 * lanes_total);
      hn::LoadInterleaved4(df, p, out[0], out[1], out[2], out[3]);
      return;
    }
  }
  HWY_ALIGN float components[4][kMaxLanes];
  for (std::size_t i = 0; i < lanes_total; ++i) {
    const glm::vec4 v = i < n ? array.fetch(first + i) : fallback;
    for (int c = 0; c < 4; ++c) components[c][i] = v[c];
  }
  for (int c = 0; c < 4; ++c) out[c] = hn::Load(df, components[c]);
}

// glm's mat4 * vec4, in its order: (m0 x + m1 y) + (m2 z + m3 w), row by row.
HWY_INLINE void transform4(const glm::mat4& m, const FloatVec v[4], FloatVec out[4]) {
  const FloatTag df;
  for (int r = 0; r < 4; ++r) {
    out[r] =
        hn::Add(hn::Add(hn::Mul(hn::Set(df, m[0][r]), v[0]), hn::Mul(hn::Set(df, m[1][r]), v[1])),
                hn::Add(hn::Mul(hn::Set(df, m[2][r]), v[2]), hn::Mul(hn::Set(df, m[3][r]), v[3])));
  }
}

// glm's mat3 * vec3: (m0 x + m1 y) + m2 z, row by row.
HWY_INLINE Vec3Lanes transform3(const glm::mat3& m, const FloatVec v[3]) {
  const FloatTag df;
  FloatVec r[3];
  for (int k = 0; k < 3; ++k) {
    r[k] =
        hn::Add(hn::Add(hn::Mul(hn::Set(df, m[0][k]), v[0]), hn::Mul(hn::Set(df, m[1][k]), v[1])),
                hn::Mul(hn::Set(df, m[2][k]), v[2]));
  }
  return {r[0], r[1], r[2]};
}

// evaluate_lighting's clamp of the lit colour to [0, 1], alpha from the side, for K vectors
// of vertices at once (light_sum_vectors: K independent chains keep the core busy).
template <std::size_t K>
HWY_INLINE void lit_colors(const shade::LightingConstants& lighting,
                           const shade::ConstantSide& side, const Vec3Lanes (&point)[K],
                           const Vec3Lanes (&normal)[K], const Vec3Lanes (&to_viewer)[K],
                           FloatVec (&out)[K][4]) {
  const FloatTag df;
  FloatVec sum[K][3];
  lanes::light_sum_vectors<K>(lighting, side, point, normal, to_viewer, sum);
  for (std::size_t j = 0; j < K; ++j) {
    for (int c = 0; c < 3; ++c) {
      out[j][c] = hn::Min(hn::Max(sum[j][c], hn::Zero(df)), hn::Set(df, 1.0f));
    }
    out[j][3] = hn::Set(df, side.alpha);
  }
}

// textbook::outcode_3d in lanes: the bits of the planes x = -+gx w, y = -+gy w, z = -+w that
// each lane is strictly beyond (gx w, gy w given: w itself for the view volume).
HWY_INLINE Int32Vec outcode_lanes(const FloatVec clip[4], FloatVec wx, FloatVec wy) {
  const Int32Tag di;
  Int32Vec code = hn::Zero(di);
  const auto bit = [&](FloatMask beyond, int value) {
    code = hn::Or(code, hn::IfThenElseZero(hn::RebindMask(di, beyond), hn::Set(di, value)));
  };
  bit(clip[0] < hn::Neg(wx), textbook::kOutLeft);
  bit(clip[0] > wx, textbook::kOutRight);
  bit(clip[1] < hn::Neg(wy), textbook::kOutBottom);
  bit(clip[1] > wy, textbook::kOutTop);
  bit(clip[2] < hn::Neg(clip[3]), textbook::kOutNear);
  bit(clip[2] > clip[3], textbook::kOutFar);
  return code;
}

// One vector of processed vertices, interleaved (x0 y0 z0 w0 x1 ...): what ProcessVerticesLanes
// copies into each vertex's ClipVertex and WindowVertex.
struct InterleavedVertices {
  const float* clip;      // 4 floats a vertex
  const float* front;     // 4
  const float* position;  // 3, the eye position
  const float* normal;    // 3, the eye normal
};

// screen_vertex (vertex_processing.cpp) for the vertices first..first+n-1 of one vector:
// valid, the two outcodes and the window vertex in lanes (softgl::to_window's operations),
// the user clip codes per vertex. `out`: their ClipVertex records, which the window vertices
// point at, or null where the draw makes none (ProcessVerticesLanes).
HWY_INLINE void screen_lanes(const ScreenOutputs& screen, const FloatVec clip[4], std::size_t first,
                             std::size_t n, const ClipVertex* out, const InterleavedVertices& v) {
  const FloatTag df;
  const Int32Tag di;
  const ScreenMapping& m = *screen.mapping;
  const FloatVec zero = hn::Zero(df), one = hn::Set(df, 1.0f);
  const FloatMask valid = hn::And(hn::And(hn::IsFinite(clip[0]), hn::IsFinite(clip[1])),
                                  hn::And(hn::IsFinite(clip[2]), hn::IsFinite(clip[3])));
  const Int32Vec view = outcode_lanes(clip, clip[3], clip[3]);
  const Int32Vec guard = outcode_lanes(clip, hn::Mul(hn::Set(df, m.planes.guard.x), clip[3]),
                                       hn::Mul(hn::Set(df, m.planes.guard.y), clip[3]));
  // to_window: 1 / w, ndc = clip * (1 / w), centre + ndc * half size, scale * ndc z + offset.
  const FloatVec inv_w = hn::Div(one, clip[3]);
  const FloatVec x = hn::Add(hn::Set(df, m.viewport.center.x),
                             hn::Mul(hn::Mul(clip[0], inv_w), hn::Set(df, m.viewport.half_size.x)));
  const FloatVec y = hn::Add(hn::Set(df, m.viewport.center.y),
                             hn::Mul(hn::Mul(clip[1], inv_w), hn::Set(df, m.viewport.half_size.y)));
  const FloatVec z = hn::Add(hn::Mul(hn::Set(df, m.viewport.depth_scale), hn::Mul(clip[2], inv_w)),
                             hn::Set(df, m.viewport.depth_offset));
  const FloatVec limit = hn::Set(df, m.max_window_coordinate);
  const FloatMask placed =
      hn::And(hn::And(clip[3] > zero, hn::And(hn::IsFinite(x), hn::IsFinite(y))),
              hn::And(hn::IsFinite(z), hn::And(hn::Abs(x) <= limit, hn::Abs(y) <= limit)));
  const FloatMask windowed =
      hn::And(hn::And(valid, placed), hn::RebindMask(df, hn::Eq(guard, hn::Zero(di))));

  // Each vertex's codes as one 32-bit word in VertexCodes' layout (view volume, guard band,
  // user planes, the flags: clip.hpp), and its window x, y, z and 1 / w interleaved: a few
  // whole copies a vertex instead of a scalar store a field.
  static_assert(offsetof(WindowVertex, z) == 8 && offsetof(WindowVertex, inv_w) == 12);
  const Int32Vec flags =
      hn::Or(hn::IfThenElseZero(hn::RebindMask(di, valid),
                                hn::Set(di, static_cast<std::int32_t>(clip::kCodesValidBit))),
             hn::IfThenElseZero(hn::RebindMask(di, windowed),
                                hn::Set(di, static_cast<std::int32_t>(clip::kCodesWindowedBit))));
  const Int32Vec packed_codes = hn::Or(hn::Or(view, hn::ShiftLeft<8>(guard)), flags);
  HWY_ALIGN std::int32_t code_words[kMaxLanes];
  HWY_ALIGN float window_xyzw[4 * kMaxLanes];
  hn::Store(packed_codes, di, code_words);
  hn::StoreInterleaved4(x, y, z, inv_w, df, window_xyzw);
  // Read once: the byte stores below may alias anything, so the compiler would reload these
  // every vertex.
  clip::VertexCodes* const codes = screen.codes + (first - screen.first);
  WindowVertex* const window = screen.window + (first - screen.first);
  const bool user_planes = m.planes.user_enabled != 0, eye_copies = m.eye_copies;
  for (std::size_t i = 0; i < n; ++i) {
    clip::VertexCodes& code = codes[i];
    std::memcpy(static_cast<void*>(&code), code_words + i, 4);
    if (user_planes) {
      glm::vec4 c;
      std::memcpy(static_cast<void*>(&c), v.clip + 4 * i, sizeof(c));
      code.user = clip::compute_user_outcode(c, m.planes);
    }
    WindowVertex& w = window[i];
    std::memcpy(static_cast<void*>(&w.xy), window_xyzw + 4 * i, 4 * sizeof(float));  // xy z 1/w
    w.varyings = out != nullptr ? &out[first + i].varyings : nullptr;
    std::memcpy(static_cast<void*>(&w.front_color), v.front + 4 * i, sizeof(w.front_color));
    if (eye_copies) {
      std::memcpy(static_cast<void*>(&w.eye_position), v.position + 3 * i, sizeof(w.eye_position));
      std::memcpy(static_cast<void*>(&w.eye_normal), v.normal + 3 * i, sizeof(w.eye_normal));
    }
  }
}

// One vector of vertices on its way through ProcessVerticesLanes.
struct VertexLanes {
  std::size_t first = 0, n = 0;  // vertices first..first+n-1
  FloatVec clip[4], color[4], front[4], back[4];
  Vec3Lanes point, normal;
};

// The results of one vector of vertices, interleaved (x0 y0 z0 w0 x1 ...) so that each
// vertex's vectors are copied into its ClipVertex whole.
struct InterleavedBuffers {
  HWY_ALIGN float clip[4 * kMaxLanes];
  HWY_ALIGN float front[4 * kMaxLanes];
  HWY_ALIGN float back[4 * kMaxLanes];
  HWY_ALIGN float texcoord[4 * kMaxLanes];
  HWY_ALIGN float position[3 * kMaxLanes];
  HWY_ALIGN float normal[3 * kMaxLanes];
};

// K vectors of vertices from `first` (the last may hold fewer than the lane count; none is
// empty): fetched, transformed, lit together (lit_colors), then written back one by one.
template <std::size_t K>
HWY_INLINE void process_vertex_vectors(const DrawState& state, const VertexTransforms& transforms,
                                       const shade::LightingConstants* lighting,
                                       const VertexStream& stream, std::size_t first,
                                       std::size_t end, ClipVertex* out,
                                       const ScreenOutputs& screen, bool second,
                                       InterleavedBuffers& buffers) {
  const FloatTag df;
  const std::size_t lanes_total = hn::Lanes(df);
  const FloatVec zero = hn::Zero(df), one = hn::Set(df, 1.0f);
  VertexLanes v[K];
  for (std::size_t j = 0; j < K; ++j) {
    VertexLanes& b = v[j];
    b.first = first + j * lanes_total;
    b.n = std::min(lanes_total, end - b.first);
    FloatVec object[4], normal_in[4];
    gather(stream.positions, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), b.first, b.n, object);
    gather(stream.colors, stream.current_color, b.first, b.n, b.color);
    gather(stream.normals, glm::vec4(stream.current_normal, 0.0f), b.first, b.n, normal_in);

    FloatVec eye[4];
    transform4(transforms.modelview, object, eye);
    transform4(transforms.modelview_projection, object, b.clip);
    const FloatVec w = hn::IfThenElse(hn::Ne(eye[3], zero), eye[3], one);
    b.point = {hn::Div(eye[0], w), hn::Div(eye[1], w), hn::Div(eye[2], w)};
    b.normal = transform3(transforms.normal_matrix, normal_in);
    if (state.normalize) {
      const FloatVec length = hn::Sqrt(lanes::dot3(b.normal, b.normal));
      const auto has_length = length > zero;
      b.normal = {hn::IfThenElse(has_length, hn::Div(b.normal.x, length), b.normal.x),
                  hn::IfThenElse(has_length, hn::Div(b.normal.y, length), b.normal.y),
                  hn::IfThenElse(has_length, hn::Div(b.normal.z, length), b.normal.z)};
    }
  }

  if (lighting == nullptr) {
    for (std::size_t j = 0; j < K; ++j) {
      for (int c = 0; c < 4; ++c) v[j].front[c] = v[j].back[c] = v[j].color[c];
    }
  } else {
    Vec3Lanes points[K], normals[K], to_viewer[K];
    for (std::size_t j = 0; j < K; ++j) {
      points[j] = v[j].point;
      normals[j] = v[j].normal;
      to_viewer[j] = lanes::to_viewer_lanes(*lighting, v[j].point);
    }
    FloatVec lit[K][4];
    lit_colors<K>(*lighting, lighting->sides[0], points, normals, to_viewer, lit);
    for (std::size_t j = 0; j < K; ++j) {
      for (int c = 0; c < 4; ++c) v[j].front[c] = v[j].back[c] = lit[j][c];
    }
    if (state.light.two_sided) {  // the back: flipped normal, back material
      const FloatVec minus = hn::Set(df, -1.0f);
      for (std::size_t j = 0; j < K; ++j) normals[j] = lanes::scale3(normals[j], minus);
      lit_colors<K>(*lighting, lighting->sides[1], points, normals, to_viewer, lit);
      for (std::size_t j = 0; j < K; ++j) {
        for (int c = 0; c < 4; ++c) v[j].back[c] = lit[j][c];
      }
    }
  }

  for (std::size_t j = 0; j < K; ++j) {
    const VertexLanes& b = v[j];
    hn::StoreInterleaved4(b.clip[0], b.clip[1], b.clip[2], b.clip[3], df, buffers.clip);
    hn::StoreInterleaved4(b.front[0], b.front[1], b.front[2], b.front[3], df, buffers.front);
    hn::StoreInterleaved3(b.point.x, b.point.y, b.point.z, df, buffers.position);
    hn::StoreInterleaved3(b.normal.x, b.normal.y, b.normal.z, df, buffers.normal);
    for (std::size_t i = 0; out != nullptr && i < b.n; ++i) {
      ClipVertex& vertex = out[b.first + i];
      Varyings& o = vertex.varyings;
      std::memcpy(&vertex.clip, buffers.clip + 4 * i, sizeof(vertex.clip));
      std::memcpy(&o.front_color, buffers.front + 4 * i, sizeof(o.front_color));
      std::memcpy(&o.eye_position, buffers.position + 3 * i, sizeof(o.eye_position));
      std::memcpy(&o.eye_normal, buffers.normal + 3 * i, sizeof(o.eye_normal));
    }
    if (second && out != nullptr) {
      FloatVec texcoord_in[4], texcoord[4];
      gather(stream.texcoords, stream.current_texcoord, b.first, b.n, texcoord_in);
      transform4(state.texture_matrix, texcoord_in, texcoord);
      hn::StoreInterleaved4(b.back[0], b.back[1], b.back[2], b.back[3], df, buffers.back);
      hn::StoreInterleaved4(texcoord[0], texcoord[1], texcoord[2], texcoord[3], df,
                            buffers.texcoord);
      for (std::size_t i = 0; i < b.n; ++i) {
        Varyings& o = out[b.first + i].varyings;
        std::memcpy(&o.back_color, buffers.back + 4 * i, sizeof(o.back_color));
        std::memcpy(&o.texcoord, buffers.texcoord + 4 * i, sizeof(o.texcoord));
        o.front_secondary = glm::vec3(0.0f);
        o.back_secondary = glm::vec3(0.0f);
      }
    }
    if (screen.mapping != nullptr) {
      screen_lanes(screen, b.clip, b.first, b.n, out,
                   {buffers.clip, buffers.front, buffers.position, buffers.normal});
    }
  }
}

// Vectors of vertices lit kVertexBatch at a time (lit_colors), the rest one at a time.
// tiny_1m Gouraud (3M lit vertices a frame), one thread, fastest of 10 frames, three
// interleaved runs: 1 vector 47.6-50.2 ms, 2: 44.2-45.1, 4: 43.4-44.2, 8: 44.5-46.7.
constexpr std::size_t kVertexBatch = 4;

void ProcessVerticesLanes(const DrawState& state, const VertexTransforms& transforms,
                          const shade::LightingConstants* lighting, const VertexStream& stream,
                          std::size_t begin, std::size_t end, ClipVertex* out,
                          const ScreenOutputs& screen) {
  const std::size_t lanes_total = hn::Lanes(FloatTag());
  // A ClipVertex's second cache line only where the draw reads it (needs_second_varyings):
  // 1M separate tiny triangles, Gouraud, 2 threads, see the commit for the measured change.
  // No ClipVertex at all where `out` is null: the window vertices and codes alone.
  const bool second = needs_second_varyings(state);
  InterleavedBuffers buffers;
  std::size_t first = begin;
  for (; end - first >= kVertexBatch * lanes_total; first += kVertexBatch * lanes_total) {
    // The batch's lines asked for before its work, written after it (bunny Gouraud, two
    // threads: the vertex pass 170 -> 122 us; asked a batch earlier than that, the same).
    if (screen.ask_for_writing) {
      const std::size_t at = first - screen.first, count = kVertexBatch * lanes_total;
      ask_lines_for_writing(screen.window + at, count * sizeof(WindowVertex));
      ask_lines_for_writing(screen.codes + at, count * sizeof(clip::VertexCodes));
    }
    process_vertex_vectors<kVertexBatch>(state, transforms, lighting, stream, first, end, out,
                                         screen, second, buffers);
  }
  for (; first < end; first += lanes_total) {
    process_vertex_vectors<1>(state, transforms, lighting, stream, first, end, out, screen, second,
                              buffers);
  }
}

}  // namespace softgl::vertex::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace softgl::vertex {

HWY_EXPORT(ProcessVerticesLanes);

void process_vertices_lanes(const DrawState& state, const VertexTransforms& transforms,
                            const shade::LightingConstants* lighting, const VertexStream& stream,
                            std::size_t begin, std::size_t end, ClipVertex* out,
                            const ScreenOutputs& screen) {
  HWY_DYNAMIC_DISPATCH(ProcessVerticesLanes)
  (state, transforms, lighting, stream, begin, end, out, screen);
}

}  // namespace softgl::vertex
#endif
