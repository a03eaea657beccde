#pragma once
// The rasterizer's precision, decided in one place (gl-rules "Which pixels a triangle covers").
//
// Window coordinates are snapped to 1/256 pixel (8 sub-pixel bits, GL_SUBPIXEL_BITS of
// llvmpipe and the D3D11 requirement). The clipper keeps every vertex inside a guard band of
// kGuardBandPixels around the viewport, and draw() limits the viewport to |origin| <=
// kMaxViewportOrigin and size <= Framebuffer::kMaxDimension (16384). So
//   |x_window| <= 32768 + 16384 + 8192 < 2^16 pixels  ->  |x_fixed| < 2^24,
// edge deltas are below 2^25, an edge function (the sum of two products of a delta and a
// coordinate difference) is below 2^51, and int64 holds every value exactly.
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace softgl::raster {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixelScale = 1 << kSubpixelBits;  // 256
inline constexpr std::int64_t kHalfPixel = kSubpixelScale / 2;      // a pixel centre's offset
inline constexpr float kGuardBandPixels = 8192.0f;
inline constexpr int kMaxViewportOrigin = 32768;
// The hard limit the setup can take without overflow whatever happened before it: 2^21
// pixels is 2^29 in fixed point, deltas stay below 2^30, edge functions below 2^61.
inline constexpr float kMaxWindowCoordinate = 2097152.0f;

// Rounds a window coordinate to the nearest 1/256 pixel, halves away from zero (llvmpipe
// rounds to nearest): std::llround's result, without its library call (a tenth of a small
// triangle's setup). d = coordinate * 256 is exact in double and has at most 24 significant
// bits below 2^30 (kMaxWindowCoordinate; larger values never reach setup), so d + 1/2 is
// exact too and truncating it is floor(d + 1/2) (tested against llround:
// SnapToSubpixel).
inline std::int64_t snap_to_subpixel(float window_coordinate) {
  const double d = static_cast<double>(window_coordinate) * static_cast<double>(kSubpixelScale);
  return d >= 0.0 ? static_cast<std::int64_t>(d + 0.5) : -static_cast<std::int64_t>(0.5 - d);
}

// snap_to_subpixel of both coordinates of a window position, the same integers: on x86 in
// one SSE2 vector of two doubles (the rounding half away from zero as d + copysign(1/2, d),
// exact for the same reason, truncated by cvttpd2dq: |d| < 2^30 fits 32 bits). A triangle's
// setup snaps six coordinates; one at a time they were a sixth of its instructions.
inline void snap_to_subpixel(const glm::vec2& window, std::int64_t& x, std::int64_t& y) {
#if defined(__SSE2__)
  static_assert(sizeof(glm::vec2) == 8);  // x and y, one 64-bit load (__m128i may alias)
  const __m128 xy = _mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(&window)));
  const __m128d d = _mm_mul_pd(_mm_cvtps_pd(xy), _mm_set1_pd(static_cast<double>(kSubpixelScale)));
  const __m128d half = _mm_or_pd(_mm_and_pd(d, _mm_set1_pd(-0.0)), _mm_set1_pd(0.5));
  const __m128i snapped = _mm_cvttpd_epi32(_mm_add_pd(d, half));
  x = _mm_cvtsi128_si32(snapped);
  y = _mm_cvtsi128_si32(_mm_shuffle_epi32(snapped, 1));
#else
  x = snap_to_subpixel(window.x);
  y = snap_to_subpixel(window.y);
#endif
}

// floor(a / b) for b > 0, also for negative a (C++ division truncates towards zero).
inline std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

// floor(a / 256) and ceil(a / 256): C++20 defines >> of a negative integer as the
// arithmetic shift, which is the floor; one instruction where floor_div takes a division by a
// constant, its remainder and a correction (a tenth of a tiny triangle's setup).
inline std::int64_t floor_subpixels_to_pixels(std::int64_t a) {
  return a >> kSubpixelBits;
}
inline std::int64_t ceil_subpixels_to_pixels(std::int64_t a) {
  return -(-a >> kSubpixelBits);
}

// The fixed-point coordinate of the centre of pixel `i`: (i + 1/2) * 256.
inline std::int64_t pixel_center_fixed(int i) {
  return static_cast<std::int64_t>(i) * kSubpixelScale + kHalfPixel;
}

}  // namespace softgl::raster
