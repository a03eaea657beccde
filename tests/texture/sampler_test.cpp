// Texture sampling arithmetic (GL 2.1 sections 3.8.8-3.8.10, 3.13), each case worked out by
// hand: level of detail, nearest and bilinear texels, wrap modes, level selection, mipmap
// completeness and the environment table.
#include <gtest/gtest.h>

#include <cmath>

#include "texture/sampler.hpp"

namespace softgl::texture {
namespace {

// A size x size level whose texel (x, y) is (x, y, level, 255) * 10, so that a sample says
// which texel and level it came from.
TextureImage labelled_level(int size, int level) {
  TextureImage image;
  image.width = image.height = size;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) image.texels.emplace_back(x * 10, y * 10, level * 10, 255);
  return image;
}

Texture2D mipmapped(int size) {
  Texture2D t;
  for (int s = size, l = 0; s >= 1; s /= 2, ++l) t.levels.push_back(labelled_level(s, l));
  return t;
}

glm::vec4 texel(int x, int y, int level) {
  return glm::vec4(x * 10, y * 10, level * 10, 255) / 255.0f;
}

void expect_near(const glm::vec4& a, const glm::vec4& b) {
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[c], b[c], 1e-5f) << "component " << c;
}

TEST(Sampler, PiecewiseLinearLog2IsExactAtPowersOfTwoAndLinearBetween) {
  for (int e = -10; e <= 10; ++e) {
    EXPECT_FLOAT_EQ(piecewise_linear_log2(std::ldexp(1.0f, e)), static_cast<float>(e));
    EXPECT_FLOAT_EQ(piecewise_linear_log2(std::ldexp(1.5f, e)), e + 0.5f);
    EXPECT_FLOAT_EQ(piecewise_linear_log2(std::ldexp(1.75f, e)), e + 0.75f);
  }
  // Never above log2, at most 0.0861 below it (at x = 1 / ln 2 in each octave).
  for (float x = 0.01f; x < 100.0f; x *= 1.01f) {
    EXPECT_LE(piecewise_linear_log2(x), std::log2(x) + 1e-6f) << x;
    EXPECT_GE(piecewise_linear_log2(x), std::log2(x) - 0.0861f) << x;
  }
}

TEST(Sampler, LevelOfDetailIsLog2OfTheLongerDerivativeInTexels) {
  Texture2D t = mipmapped(16);
  Derivatives d;
  d.d_dx = {1.0f / 16.0f, 0.0f};  // one texel per pixel: lambda 0
  d.d_dy = {0.0f, 0.5f / 16.0f};
  EXPECT_FLOAT_EQ(level_of_detail(t, d), 0.0f);
  d.d_dx = {0.0f, 0.0f};
  d.d_dy = {0.0f, 4.0f / 16.0f};  // four texels per pixel: exactly 2
  EXPECT_FLOAT_EQ(level_of_detail(t, d), 2.0f);
  // Length 5 texels: rho^2 = 25 = 1.5625 * 2^4, so lambda = (4 + 0.5625) / 2, as llvmpipe,
  // 0.041 below log2(5).
  d.d_dy = {3.0f / 16.0f, 4.0f / 16.0f};
  EXPECT_FLOAT_EQ(level_of_detail(t, d), 2.28125f);
  d.d_dx = {-4.0f / 16.0f, 3.0f / 16.0f};  // the same length in x: the same lambda
  d.d_dy = {1.0f / 16.0f, 0.0f};
  EXPECT_FLOAT_EQ(level_of_detail(t, d), 2.28125f);
  t.max_lod = 1.5f;
  EXPECT_FLOAT_EQ(level_of_detail(t, d), 1.5f);  // clamped to GL_TEXTURE_MAX_LOD
}

TEST(Sampler, NearestPicksTheTexelThatHoldsTheCoordinate) {
  Texture2D t = mipmapped(4);
  t.min_filter = t.mag_filter = TextureFilter::Nearest;
  expect_near(sample(t, {0.30f, 0.80f}, 0.0f), texel(1, 3, 0));   // u = 1.2, v = 3.2
  expect_near(sample(t, {1.30f, -0.20f}, 0.0f), texel(1, 3, 0));  // repeat: 0.3, 0.8
  t.wrap_s = t.wrap_t = TextureWrap::ClampToEdge;
  expect_near(sample(t, {1.30f, -0.20f}, 0.0f), texel(3, 0, 0));
  t.wrap_s = TextureWrap::MirroredRepeat;
  expect_near(sample(t, {1.30f, 0.5f}, 0.0f), texel(2, 2, 0));  // mirrored: 0.7 -> texel 2
}

TEST(Sampler, LinearWeightsTheFourNearestTexelCentres) {
  Texture2D t = mipmapped(4);
  t.mag_filter = TextureFilter::Linear;
  // u = 0.25 * 4 - 0.5 = 0.5 between texels 0 and 1; v = 0.5 * 4 - 0.5 = 1.5 between 1 and 2.
  const glm::vec4 expected =
      0.25f * (texel(0, 1, 0) + texel(1, 1, 0) + texel(0, 2, 0) + texel(1, 2, 0));
  expect_near(sample(t, {0.25f, 0.5f}, -1.0f), expected);
  // GL_CLAMP at s = 0: u = -0.5 is halfway between the border and texel 0.
  t.wrap_s = TextureWrap::Clamp;
  t.border_color = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
  const glm::vec4 edge = sample(t, {0.0f, 0.5f}, -1.0f);
  expect_near(edge, 0.5f * t.border_color + 0.25f * (texel(0, 1, 0) + texel(0, 2, 0)));
}

TEST(Sampler, MipmapLevelsAreChosenAsEquations327To329Say) {
  Texture2D t = mipmapped(16);  // levels 0..4
  t.mag_filter = TextureFilter::Nearest;
  t.min_filter = TextureFilter::NearestMipmapNearest;
  EXPECT_NEAR(sample(t, {0.5f, 0.5f}, 0.4f).b, 0.0f, 1e-6f);         // lambda <= 1/2: level 0
  EXPECT_NEAR(sample(t, {0.5f, 0.5f}, 1.4f).b, 10.0f / 255, 1e-6f);  // ceil(1.9) - 1 = 1
  EXPECT_NEAR(sample(t, {0.5f, 0.5f}, 1.6f).b, 20.0f / 255, 1e-6f);  // ceil(2.1) - 1 = 2
  EXPECT_NEAR(sample(t, {0.5f, 0.5f}, 9.0f).b, 40.0f / 255, 1e-6f);  // q = 4
  t.min_filter = TextureFilter::NearestMipmapLinear;
  // Levels 1 and 2 (blue 10 and 20) blended by f in llvmpipe's 8 bits: 10 + (10 * 64 + 128) / 256
  // = 13 for f = 1/4 (12.5 exactly), 10 + (10 * 192 + 128) / 256 = 18 for 3/4 (17.5).
  EXPECT_NEAR(sample(t, {0.5f, 0.5f}, 1.25f).b, 13.0f / 255, 1e-6f);
  EXPECT_NEAR(sample(t, {0.5f, 0.5f}, 1.75f).b, 18.0f / 255, 1e-6f);
  EXPECT_NEAR(sample(t, {0.5f, 0.5f}, 1.0f).b, 10.0f / 255, 1e-6f);
  // The switch-over point is c = 0 for every filter pair (as llvmpipe and GL 3.1+; GL 2.1
  // asked for 1/2 with LINEAR / NEAREST_MIPMAP_*): 0.4 minifies (the nearest texel of level 0),
  // -0.1 magnifies (bilinear).
  t.mag_filter = TextureFilter::Linear;
  t.min_filter = TextureFilter::NearestMipmapNearest;
  expect_near(sample(t, {0.5f, 0.5f}, 0.4f), texel(8, 8, 0));
  expect_near(sample(t, {0.5f, 0.5f}, -0.1f),
              0.25f * (texel(7, 7, 0) + texel(8, 7, 0) + texel(7, 8, 0) + texel(8, 8, 0)));
}

TEST(Sampler, CompletenessNeedsEveryLevelOfTheChain) {
  Texture2D t = mipmapped(8);
  EXPECT_TRUE(t.complete());
  t.levels.pop_back();  // no 1 x 1 level
  EXPECT_FALSE(t.complete());
  t.min_filter = TextureFilter::Linear;  // no mipmaps needed
  EXPECT_TRUE(t.complete());
  t.min_filter = TextureFilter::LinearMipmapLinear;
  t.max_level = 2;  // the chain may stop at GL_TEXTURE_MAX_LEVEL
  EXPECT_TRUE(t.complete());
  t.levels[1].width = 3;
  EXPECT_FALSE(t.complete());
}

TEST(Sampler, EnvironmentFollowsTables322And323) {
  TextureState s;
  s.env_color = {0.2f, 0.4f, 0.6f, 0.8f};
  const glm::vec4 cf(0.5f, 0.5f, 1.0f, 0.5f), ct(0.2f, 0.8f, 0.4f, 0.25f);
  s.env_mode = TextureEnvMode::Modulate;
  expect_near(apply_environment(s, TextureFormat::RGBA, cf, ct), cf * ct);
  expect_near(apply_environment(s, TextureFormat::RGB, cf, ct),
              glm::vec4(glm::vec3(cf) * glm::vec3(ct), cf.a));
  s.env_mode = TextureEnvMode::Decal;
  expect_near(apply_environment(s, TextureFormat::RGBA, cf, ct),
              glm::vec4(glm::vec3(cf) * 0.75f + glm::vec3(ct) * 0.25f, cf.a));
  s.env_mode = TextureEnvMode::Blend;
  // Luminance: L = 0.2 (the red of the stored (L, L, L, 1)).
  const glm::vec4 l(0.2f, 0.2f, 0.2f, 1.0f);
  expect_near(apply_environment(s, TextureFormat::Luminance, cf, l),
              glm::vec4(glm::vec3(cf) * 0.8f + glm::vec3(s.env_color) * 0.2f, cf.a));
  // Intensity blends alpha too: Af (1 - It) + Ac It.
  EXPECT_NEAR(apply_environment(s, TextureFormat::Intensity, cf, l).a, 0.5f * 0.8f + 0.8f * 0.2f,
              1e-6f);
  s.env_mode = TextureEnvMode::Replace;
  expect_near(apply_environment(s, TextureFormat::Alpha, cf, ct), glm::vec4(glm::vec3(cf), ct.a));
  s.env_mode = TextureEnvMode::Add;
  expect_near(apply_environment(s, TextureFormat::RGBA, cf, ct),
              glm::vec4(0.7f, 1.0f, 1.0f, 0.5f * 0.25f));  // clamped to 1
}

}  // namespace
}  // namespace softgl::texture
