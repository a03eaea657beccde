#pragma once
// Fog (GL 2.1 section 3.10), applied to a fragment's colour after shading and before the
// per-fragment operations. The factor is computed per fragment from the interpolated eye
// distance, as Mesa's fixed-function fragment program does; when end == start the linear
// factor is end - c (Mesa's scale of 1 for an empty range, where the spec divides by zero).
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

#include "softgl/draw.hpp"

namespace softgl::shade {

inline float fog_factor(const FogState& fog, float c) {
  float f = 1.0f;
  switch (fog.mode) {
    case FogMode::Linear: {
      const float range = fog.end - fog.start;
      f = (fog.end - c) * (range != 0.0f ? 1.0f / range : 1.0f);
      break;
    }
    case FogMode::Exp:
      f = std::exp(-fog.density * c);
      break;
    case FogMode::Exp2: {
      const float dc = fog.density * c;
      f = std::exp(-dc * dc);
      break;
    }
  }
  return std::clamp(f, 0.0f, 1.0f);
}

// `eye_z`: the fragment's interpolated eye-space z (its distance is |eye_z|).
inline glm::vec4 apply_fog(const FogState& fog, const glm::vec4& color, float eye_z) {
  if (!fog.enabled) return color;
  const float c = fog.from_fragment_depth ? std::abs(eye_z) : fog.coordinate;
  const float f = fog_factor(fog, c);
  const glm::vec3 rgb = f * glm::vec3(color) + (1.0f - f) * glm::vec3(fog.color);
  return glm::vec4(rgb, color.a);
}

}  // namespace softgl::shade
