#pragma once
// Fixed-function lighting state, as OpenGL 1.x defines it (GL 2.1 spec section 2.14.1,
// "Lighting"), with the course text's Phong model (slides 38-45) as a named variant of the
// specular term.
#include <array>
#include <glm/glm.hpp>

namespace softgl {

// Which specular term the lighting equation uses.
enum class SpecularModel {
  BlinnPhong,  // OpenGL's: max(N.H, 0)^shininess with H = normalize(L + V)
  Phong,       // the course text's (slide 42): max(R.V, 0)^n with R = 2(N.L)N - L
};

// One light source; every vector is in eye coordinates (GL transforms the position by the
// modelview matrix current when glLight(GL_POSITION) is called).
struct Light {
  bool enabled = false;
  glm::vec4 ambient{0, 0, 0, 1};
  glm::vec4 diffuse{1, 1, 1, 1};
  glm::vec4 specular{1, 1, 1, 1};
  glm::vec4 position{0, 0, 1, 0};  // w == 0: directional (towards the light); w != 0: positional
  glm::vec3 spot_direction{0, 0, -1};
  float spot_exponent = 0.0f;          // 0..128
  float spot_cutoff_degrees = 180.0f;  // 0..90, or 180 for no spotlight
  float constant_attenuation = 1.0f;   // kc
  float linear_attenuation = 0.0f;     // kl
  float quadratic_attenuation = 0.0f;  // kq
};

// GL's defaults for the front and back material (GL 2.1 table 2.11).
struct Material {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};   // ka
  glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};   // kd
  glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};  // ks
  glm::vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
  float shininess = 0.0f;  // the specular exponent n; GL allows [0, 128], the text [1, 128]
};

// Which terms of the equation make the lit colour: all of them (GL), or one alone, so that a
// learner sees what each contributes (course text slides 40-45). `Ambient` is everything that
// does not depend on the light's direction: emission, global ambient x ambient_m, and each
// light's att * spot * ambient_m * ambient_l (slide 44's I_a k_a). `Diffuse` and `Specular`
// are the sums over the lights of those terms (slides 40 and 42). The terms alone add up to
// the full colour before it is clamped.
enum class LightingTerm { All, Ambient, Diffuse, Specular };

// glColorMaterial: which material properties follow the current (vertex) colour.
enum class ColorMaterialMode { Ambient, Diffuse, Specular, Emission, AmbientAndDiffuse };

inline constexpr int kMaxLights = 8;

struct LightingState {
  std::array<Light, kMaxLights> lights{};
  Material front{};
  Material back{};
  glm::vec4 global_ambient{0.2f, 0.2f, 0.2f, 1.0f};  // GL_LIGHT_MODEL_AMBIENT
  bool local_viewer = false;                         // GL_LIGHT_MODEL_LOCAL_VIEWER
  bool two_sided = false;                            // GL_LIGHT_MODEL_TWO_SIDE
  bool color_material = false;                       // glEnable(GL_COLOR_MATERIAL)
  // GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR (GL 2.1 section 2.14.1): the
  // specular term is a secondary colour, added after texturing (section 3.9), so that a
  // texture does not tint highlights.
  bool separate_specular = false;
  ColorMaterialMode color_material_mode = ColorMaterialMode::AmbientAndDiffuse;
  SpecularModel specular_model = SpecularModel::BlinnPhong;
  LightingTerm term = LightingTerm::All;  // not GL state: All is what GL computes
};

// The inputs of the lighting equation at one point (a vertex for Gouraud, a fragment for
// Phong shading), all in eye coordinates. `normal` must already be unit length and face the
// side being lit (negated for the back side of two-sided lighting).
struct SurfacePoint {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0, 0, 1};
  glm::vec4 color{1.0f};  // the current colour, used by colour material
};

// The terms of the equation, kept apart so that a learner can render one of them alone.
struct LightingTerms {
  glm::vec3 emission_and_global_ambient{0.0f};
  glm::vec3 ambient{0.0f};   // sum over lights of att * spot * ambient_m * ambient_l
  glm::vec3 diffuse{0.0f};   // sum over lights of att * spot * max(N.L, 0) * diffuse_m * diffuse_l
  glm::vec3 specular{0.0f};  // sum over lights of att * spot * S * specular_m * specular_l
  float alpha = 1.0f;        // the diffuse material's alpha
};

// The material actually in effect at a point: `material` with the colour-material
// substitution applied.
Material effective_material(const LightingState& state, const Material& material,
                            const glm::vec4& color);

// Evaluates every term of the lighting equation for `material` (front or back) at `point`.
LightingTerms evaluate_lighting_terms(const LightingState& state, const Material& material,
                                      const SurfacePoint& point);

// The sum of the terms `term` selects, unclamped (the colour of section 2.14.1 before its
// clamp when `term` is All).
glm::vec3 sum_terms(const LightingTerms& terms, LightingTerm term);

// The lit colour: the sum of the terms state.term selects (all of them by default), clamped
// to [0, 1] (GL 2.1 section 2.14.1). Alpha is the diffuse material's whatever the term.
// The lit colour as GL_SEPARATE_SPECULAR_COLOR splits it: the primary colour (emission,
// ambient, diffuse; the diffuse alpha), clamped, and the secondary (specular), clamped.
struct SeparateColors {
  glm::vec4 primary{0.0f};
  glm::vec3 secondary{0.0f};
};
SeparateColors evaluate_lighting_separate(const LightingState& state, const Material& material,
                                          const SurfacePoint& point);

glm::vec4 evaluate_lighting(const LightingState& state, const Material& material,
                            const SurfacePoint& point);

}  // namespace softgl
