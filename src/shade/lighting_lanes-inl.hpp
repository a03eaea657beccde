// The lighting equation (GL 2.1 section 2.14.1) on SIMD lanes, for the state
// LightingConstants covers (lighting_constants.hpp): one vertex (vertex/vertex_lanes.cpp) or
// one pixel (pipeline/span_shading.cpp) a lane. Compiled once per Highway target by the
// files that include it after <hwy/foreach_target.h>, hence the per-target include guard
// (Highway's "-inl" convention) in place of #pragma once.
#if defined(SOFTGL_SHADE_LIGHTING_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SOFTGL_SHADE_LIGHTING_LANES_INL_H_
#undef SOFTGL_SHADE_LIGHTING_LANES_INL_H_
#else
#define SOFTGL_SHADE_LIGHTING_LANES_INL_H_
#endif

#include <cstddef>

#include <hwy/highway.h>

#include <hwy/contrib/math/math-inl.h>

#include "shade/lighting_constants.hpp"

HWY_BEFORE_NAMESPACE();
namespace softgl::shade::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using LaneTag = hn::ScalableTag<float>;
using LaneVec = hn::Vec<LaneTag>;

// Three-component vectors of lanes.
struct Vec3Lanes {
  LaneVec x, y, z;
};

HWY_INLINE LaneVec dot3(const Vec3Lanes& a, const Vec3Lanes& b) {
  return hn::Add(hn::Add(hn::Mul(a.x, b.x), hn::Mul(a.y, b.y)), hn::Mul(a.z, b.z));
}

HWY_INLINE Vec3Lanes scale3(const Vec3Lanes& v, LaneVec s) {
  return {hn::Mul(v.x, s), hn::Mul(v.y, s), hn::Mul(v.z, s)};
}

// lighting.cpp's normalize_or_zero: the zero vector stays zero.
HWY_INLINE Vec3Lanes normalize_or_zero(const Vec3Lanes& v) {
  const LaneTag df;
  const LaneVec length_squared = dot3(v, v);
  const LaneVec inv = hn::Div(hn::Set(df, 1.0f), hn::Sqrt(length_squared));
  return scale3(v, hn::IfThenElseZero(length_squared > hn::Zero(df), inv));
}

// V: towards the eye at the origin under GL_LIGHT_MODEL_LOCAL_VIEWER, else (0, 0, 1).
HWY_INLINE Vec3Lanes to_viewer_lanes(const LightingConstants& lighting, const Vec3Lanes& point) {
  const LaneTag df;
  if (!lighting.local_viewer) return {hn::Zero(df), hn::Zero(df), hn::Set(df, 1.0f)};
  return normalize_or_zero(scale3(point, hn::Set(df, -1.0f)));
}

// n where the exponent is a whole number n in [1, 128] (glMaterial's range), else 0.
inline unsigned integral_exponent(float shininess) {
  if (!(shininess >= 1.0f && shininess <= 128.0f)) return 0;
  const auto n = static_cast<unsigned>(shininess);
  return static_cast<float>(n) == shininess ? n : 0;
}

// base[j]^n for n >= 1 by binary powering from the lowest bit, the K chains side by side.
template <std::size_t K>
HWY_INLINE void integral_powers(const LaneVec (&base)[K], unsigned n, LaneVec (&out)[K]) {
  LaneVec square[K];
  for (std::size_t j = 0; j < K; ++j) {
    square[j] = base[j];
    out[j] = hn::Set(LaneTag(), 1.0f);  // 1 x is x exactly
  }
  for (;;) {
    if ((n & 1u) != 0) {
      for (std::size_t j = 0; j < K; ++j) out[j] = hn::Mul(out[j], square[j]);
    }
    n >>= 1;
    if (n == 0) return;
    for (std::size_t j = 0; j < K; ++j) square[j] = hn::Mul(square[j], square[j]);
  }
}

// cosine[j]^shininess for cosines in [0, 1], pow(0, 0) = 1: a whole exponent (the usual
// material; glMaterial takes [0, 128]) by squares, any other by exp(n log(cosine)) of
// Highway's math library. Both are within a few float ulps of std::pow (the scalar path's);
// the squares cost at most 13 multiplications (n = 127) where Exp and Log cost about 9 ns a
// vector here (sphere_6k Phong, one thread: 7.0-7.2 -> 6.1-6.4 ms; tiny_1m Gouraud
// 37.4-37.7 -> 34.3-35.1).
template <std::size_t K>
HWY_INLINE void highlights(float shininess, const LaneVec (&cosine)[K], LaneVec (&out)[K]) {
  const LaneTag df;
  const LaneVec zero = hn::Zero(df), one = hn::Set(df, 1.0f);
  if (const unsigned n = integral_exponent(shininess); n != 0) {
    integral_powers<K>(cosine, n, out);
    return;
  }
  for (std::size_t j = 0; j < K; ++j) {
    out[j] = one;
    if (shininess == 0.0f) continue;
    const auto lit = cosine[j] > zero;
    const LaneVec exponent =
        hn::Max(hn::Mul(hn::Set(df, shininess), hn::Log(df, hn::IfThenElse(lit, cosine[j], one))),
                hn::Set(df, -87.0f));  // below that the highlight is 0 in any colour
    out[j] = hn::IfThenElseZero(lit, hn::Exp(df, exponent));
  }
}

// The unclamped red, green and blue of the lit colour of `side` at eye-space `point` with
// unit `normal` (already facing the side lit), the viewer direction from to_viewer_lanes;
// alpha is side.alpha; highlights as `highlights` makes them. K vectors of lanes at a time, each
// step for all K before the next: one vector's steps form a chain of dependent square roots,
// divisions, Log and Exp that leaves the core's units mostly idle, and K independent chains fill
// them (the per-pixel Phong loop lights several queued vectors at once). Each lane's arithmetic is
// the same whatever K.
template <std::size_t K>
HWY_INLINE void light_sum_vectors(const LightingConstants& lighting, const ConstantSide& side,
                                  const Vec3Lanes (&point)[K], const Vec3Lanes (&normal)[K],
                                  const Vec3Lanes (&to_viewer)[K], LaneVec (&sum)[K][3]) {
  const LaneTag df;
  const LaneVec zero = hn::Zero(df), one = hn::Set(df, 1.0f);
  for (std::size_t j = 0; j < K; ++j) {
    for (int c = 0; c < 3; ++c) sum[j][c] = hn::Set(df, side.emission_and_global_ambient[c]);
  }
  for (int i = 0; i < lighting.light_count; ++i) {
    const ConstantLight& light = lighting.lights[i];
    Vec3Lanes to_light[K];
    LaneVec attenuation[K];
    for (std::size_t j = 0; j < K; ++j) {
      attenuation[j] = one;
      if (light.positional) {
        const Vec3Lanes towards{hn::Sub(hn::Set(df, light.position.x), point[j].x),
                                hn::Sub(hn::Set(df, light.position.y), point[j].y),
                                hn::Sub(hn::Set(df, light.position.z), point[j].z)};
        const LaneVec distance = hn::Sqrt(dot3(towards, towards));
        to_light[j] = scale3(towards, hn::IfThenElseZero(distance > zero, hn::Div(one, distance)));
        // distance_attenuation: 1 / (kc + kl d + kq d^2), capped; 1 where not positive.
        const LaneVec denominator = hn::Add(
            hn::Add(hn::Set(df, light.constant), hn::Mul(hn::Set(df, light.linear), distance)),
            hn::Mul(hn::Mul(hn::Set(df, light.quadratic), distance), distance));
        attenuation[j] = hn::IfThenElse(
            denominator > zero, hn::Min(hn::Div(one, denominator), hn::Set(df, 1e30f)), one);
      } else {
        to_light[j] = {hn::Set(df, light.direction.x), hn::Set(df, light.direction.y),
                       hn::Set(df, light.direction.z)};
      }
    }
    LaneVec n_dot_l[K], cosine[K];
    for (std::size_t j = 0; j < K; ++j) {
      n_dot_l[j] = dot3(normal[j], to_light[j]);
      // Blinn-Phong: max(N.H, 0)^shininess where N.L > 0 (pow(0, 0) = 1).
      const Vec3Lanes half_vector = normalize_or_zero({hn::Add(to_light[j].x, to_viewer[j].x),
                                                       hn::Add(to_light[j].y, to_viewer[j].y),
                                                       hn::Add(to_light[j].z, to_viewer[j].z)});
      cosine[j] = hn::Max(dot3(normal[j], half_vector), zero);
    }
    LaneVec highlight[K];
    highlights<K>(side.shininess, cosine, highlight);
    for (std::size_t j = 0; j < K; ++j) {
      highlight[j] = hn::IfThenElseZero(n_dot_l[j] > zero, highlight[j]);
    }
    for (std::size_t j = 0; j < K; ++j) {
      const LaneVec diffuse = hn::Mul(attenuation[j], hn::Max(n_dot_l[j], zero));
      const LaneVec specular = hn::Mul(attenuation[j], highlight[j]);
      for (int c = 0; c < 3; ++c) {
        sum[j][c] = hn::Add(sum[j][c], hn::Mul(attenuation[j], hn::Set(df, side.ambient[i][c])));
        sum[j][c] = hn::Add(sum[j][c], hn::Mul(diffuse, hn::Set(df, side.diffuse[i][c])));
        sum[j][c] = hn::Add(sum[j][c], hn::Mul(specular, hn::Set(df, side.specular[i][c])));
      }
    }
  }
}

}  // namespace softgl::shade::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
