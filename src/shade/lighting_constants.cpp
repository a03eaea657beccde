#include "shade/lighting_constants.hpp"

#include <algorithm>
#include <cmath>

namespace softgl::shade {

bool make_lighting_constants(const LightingState& light, LightingConstants& out) {
  if (light.color_material || light.term != LightingTerm::All ||
      light.specular_model != SpecularModel::BlinnPhong) {
    return false;
  }
  out = LightingConstants{};
  out.local_viewer = light.local_viewer;
  const Light* enabled[kMaxLights];
  for (const Light& l : light.lights) {
    if (!l.enabled) continue;
    if (l.spot_cutoff_degrees != 180.0f) return false;  // spot cones: evaluate_lighting
    enabled[out.light_count++] = &l;
  }
  for (int i = 0; i < out.light_count; ++i) {
    const Light& l = *enabled[i];
    ConstantLight& p = out.lights[i];
    p.positional = l.position.w != 0.0f;
    if (p.positional) {
      p.position = glm::vec3(l.position) / l.position.w;
    } else {
      const glm::vec3 d(l.position);
      const float length_squared = glm::dot(d, d);
      p.direction = length_squared > 0.0f ? d / std::sqrt(length_squared) : glm::vec3(0.0f);
    }
    p.constant = l.constant_attenuation;
    p.linear = l.linear_attenuation;
    p.quadratic = l.quadratic_attenuation;
  }
  const Material* materials[2] = {&light.front, &light.back};
  for (int side = 0; side < 2; ++side) {
    const Material& m = *materials[side];
    ConstantSide& s = out.sides[side];
    s.emission_and_global_ambient =
        glm::vec3(m.emission) + glm::vec3(m.ambient) * glm::vec3(light.global_ambient);
    s.alpha = std::clamp(m.diffuse.a, 0.0f, 1.0f);
    s.shininess = m.shininess;
    for (int i = 0; i < out.light_count; ++i) {
      s.ambient[i] = glm::vec3(m.ambient) * glm::vec3(enabled[i]->ambient);
      s.diffuse[i] = glm::vec3(m.diffuse) * glm::vec3(enabled[i]->diffuse);
      s.specular[i] = glm::vec3(m.specular) * glm::vec3(enabled[i]->specular);
    }
  }
  return true;
}

}  // namespace softgl::shade
