// The fixed-function lighting equation (GL 2.1 spec section 2.14.1, "Lighting"):
//
//   c = e_m + a_m * a_s
//     + sum over enabled lights i of att_i * spot_i * (a_m * a_li
//                                                     + (N (.) L_i) d_m * d_li
//                                                     + f_i (N (.) H_i)^s_m * s_m * s_li)
//
// where (.) is the dot product clamped at zero and f_i = 1 when N.L_i > 0, else 0. The course
// text's Phong model (slides 38-45) is the same sum with (R.V)^n (slide 42) as the specular
// factor. Called once per vertex (Gouraud) or per fragment (Phong shading): no allocation, no
// indirection, everything on the stack.
#include <algorithm>
#include <cmath>

#include "softgl/lighting.hpp"

namespace softgl {

namespace {

// The spec's (.) operator: max(a.b, 0) (section 2.14.1).
float clamped_dot(const glm::vec3& a, const glm::vec3& b) {
  return std::max(glm::dot(a, b), 0.0f);
}

// glm::normalize returns NaNs for the zero vector, which happens for H when L = -V (light
// straight behind the viewer) or for L when the light sits on the point. A zero vector makes
// the dot products that use it 0 instead of poisoning the sum.
glm::vec3 normalize_or_zero(const glm::vec3& v) {
  const float length_squared = glm::dot(v, v);
  return length_squared > 0.0f ? v / std::sqrt(length_squared) : glm::vec3(0.0f);
}

// The unit vector L from the point towards light i, and the distance attenuation att_i.
struct LightDirection {
  glm::vec3 to_light{0.0f};
  float attenuation = 1.0f;
};

// att_i = 1 / (k_c + k_l d + k_q d^2). GL requires the three constants to be non-negative
// but does not say what k_c = k_l = k_q = 0 means (or a light sitting on the point with
// k_c = 0): the denominator is 0 and the spec's formula gives infinity, which would turn
// every 0 colour component it multiplies into NaN. softgl treats a denominator that is not
// positive (or not a number) as "no attenuation", att = 1. A tiny positive denominator is
// capped at kMaxAttenuation: that saturates every channel it lights, and the sum of eight
// lights stays finite.
constexpr float kMaxAttenuation = 1e30f;

float distance_attenuation(const Light& light, float distance) {
  const float denominator = light.constant_attenuation + light.linear_attenuation * distance +
                            light.quadratic_attenuation * distance * distance;
  if (!(denominator > 0.0f)) return 1.0f;  // also catches NaN
  return std::min(1.0f / denominator, kMaxAttenuation);
}

LightDirection light_direction(const Light& light, const glm::vec3& point) {
  // w == 0: a directional light; L is its position's direction and att_i = 1.
  if (light.position.w == 0.0f) return {normalize_or_zero(glm::vec3(light.position)), 1.0f};
  // w != 0: the light is at the homogeneous point P_l, i.e. at P_l.xyz / P_l.w, and
  // att_i = 1 / (k_c + k_l d + k_q d^2) with d its distance to the point.
  const glm::vec3 towards = glm::vec3(light.position) / light.position.w - point;
  const float distance = glm::length(towards);
  const glm::vec3 unit = distance > 0.0f ? towards / distance : glm::vec3(0.0f);
  return {unit, distance_attenuation(light, distance)};
}

// spot_i: 1 for a cutoff of 180 degrees; else, with D the normalised spot direction,
// ((-L) (.) D)^exponent inside the cone ((-L) (.) D >= cos(cutoff)) and 0 outside.
// std::pow(x, 0) is 1 for every x, which is the spec's convention 0^0 = 1.
float spot_factor(const Light& light, const glm::vec3& to_light) {
  if (light.spot_cutoff_degrees == 180.0f) return 1.0f;
  const float cos_angle = clamped_dot(-to_light, normalize_or_zero(light.spot_direction));
  if (cos_angle < std::cos(glm::radians(light.spot_cutoff_degrees))) return 0.0f;
  return std::pow(cos_angle, light.spot_exponent);
}

// The specular factor f_i * (N (.) H)^shininess (GL) or f_i * (R (.) V)^n (slide 42), with
// the same gate f_i: no highlight on a surface facing away from the light.
float specular_factor(SpecularModel model, const glm::vec3& normal, const glm::vec3& to_light,
                      const glm::vec3& to_viewer, float n_dot_l, float shininess) {
  if (n_dot_l <= 0.0f) return 0.0f;
  float cosine = 0.0f;
  if (model == SpecularModel::BlinnPhong) {
    const glm::vec3 half_vector = normalize_or_zero(to_light + to_viewer);
    cosine = clamped_dot(normal, half_vector);
  } else {
    const glm::vec3 reflected = 2.0f * n_dot_l * normal - to_light;  // R = 2(N.L)N - L
    cosine = clamped_dot(reflected, to_viewer);
  }
  return std::pow(cosine, shininess);  // pow(0, 0) == 1, as the spec defines 0^0
}

}  // namespace

LightingTerms evaluate_lighting_terms(const LightingState& state, const Material& material,
                                      const SurfacePoint& point) {
  const Material m = effective_material(state, material, point.color);
  const glm::vec3 ambient_m(m.ambient);
  const glm::vec3 diffuse_m(m.diffuse);
  const glm::vec3 specular_m(m.specular);

  LightingTerms terms;
  terms.emission_and_global_ambient =
      glm::vec3(m.emission) + ambient_m * glm::vec3(state.global_ambient);
  terms.alpha = m.diffuse.a;  // "the alpha value of the resulting colour is d_cm's alpha"

  // V: towards the eye at the origin of eye space under GL_LIGHT_MODEL_LOCAL_VIEWER, else the
  // fixed direction (0, 0, 1) of an infinitely distant viewer.
  const glm::vec3 to_viewer =
      state.local_viewer ? normalize_or_zero(-point.position) : glm::vec3(0.0f, 0.0f, 1.0f);

  for (const Light& light : state.lights) {
    if (!light.enabled) continue;
    const LightDirection direction = light_direction(light, point.position);
    const float spot = spot_factor(light, direction.to_light);
    if (spot == 0.0f) continue;  // outside the cone: no ambient either (att * spot = 0)
    const float scale = direction.attenuation * spot;

    const float n_dot_l = glm::dot(point.normal, direction.to_light);
    const float specular = specular_factor(state.specular_model, point.normal, direction.to_light,
                                           to_viewer, n_dot_l, m.shininess);
    terms.ambient += scale * ambient_m * glm::vec3(light.ambient);
    terms.diffuse += (scale * std::max(n_dot_l, 0.0f)) * diffuse_m * glm::vec3(light.diffuse);
    terms.specular += (scale * specular) * specular_m * glm::vec3(light.specular);
  }
  return terms;
}

glm::vec3 sum_terms(const LightingTerms& terms, LightingTerm term) {
  switch (term) {
    case LightingTerm::Ambient:
      return terms.emission_and_global_ambient + terms.ambient;
    case LightingTerm::Diffuse:
      return terms.diffuse;
    case LightingTerm::Specular:
      return terms.specular;
    case LightingTerm::All:
      break;
  }
  return terms.emission_and_global_ambient + terms.ambient + terms.diffuse + terms.specular;
}

glm::vec4 evaluate_lighting(const LightingState& state, const Material& material,
                            const SurfacePoint& point) {
  const LightingTerms terms = evaluate_lighting_terms(state, material, point);
  const glm::vec3 sum = sum_terms(terms, state.term);
  // "The resulting colour is clamped to [0, 1]" (section 2.14.1); alpha too, since a material
  // alpha may be set outside that range.
  return glm::clamp(glm::vec4(sum, terms.alpha), 0.0f, 1.0f);
}

SeparateColors evaluate_lighting_separate(const LightingState& state, const Material& material,
                                          const SurfacePoint& point) {
  const LightingTerms terms = evaluate_lighting_terms(state, material, point);
  const glm::vec3 primary = terms.emission_and_global_ambient + terms.ambient + terms.diffuse;
  return {glm::clamp(glm::vec4(primary, terms.alpha), 0.0f, 1.0f),
          glm::clamp(terms.specular, 0.0f, 1.0f)};
}

}  // namespace softgl
