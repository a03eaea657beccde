#pragma once
// The lighting equation's per-draw constants for the SIMD loops (vertex/vertex_lanes.cpp per
// vertex, pipeline/span_shading.cpp per pixel): GL's equation (section 2.14.1) for the common
// state — any number of directional or positional lights with distance attenuation, no spot
// cones, no colour material, Blinn-Phong highlights, local or infinite viewer, one or two
// sides — with each light's products of material and light colours made once per draw.
// (lighting.cpp's evaluate_lighting takes every other lighting state.)
#include <glm/glm.hpp>

#include "softgl/lighting.hpp"

namespace softgl::shade {

struct ConstantLight {
  bool positional = false;
  glm::vec3 position{0.0f};   // positional: the light's eye position (P / w)
  glm::vec3 direction{0.0f};  // directional: the unit vector towards it
  float constant = 1.0f, linear = 0.0f, quadratic = 0.0f;
};

struct ConstantSide {  // what depends on the material of one side (front, back)
  glm::vec3 emission_and_global_ambient{0.0f};
  float alpha = 1.0f;  // the diffuse material's alpha, clamped
  float shininess = 0.0f;
  glm::vec3 ambient[kMaxLights]{}, diffuse[kMaxLights]{}, specular[kMaxLights]{};  // m x light
};

struct LightingConstants {
  int light_count = 0;  // the enabled lights, in order
  ConstantLight lights[kMaxLights]{};
  bool local_viewer = false;
  ConstantSide sides[2]{};  // 0: front, 1: back
};

// Fills `out` for `state` and returns true when the state is one the constants cover (above;
// GL_SEPARATE_SPECULAR_COLOR is the caller's to check: the loops make one colour).
bool make_lighting_constants(const LightingState& state, LightingConstants& out);

}  // namespace softgl::shade
