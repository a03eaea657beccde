// Fog factors and blending (GL 2.1 section 3.10, equations 3.16-3.18).
#include <gtest/gtest.h>

#include <cmath>

#include "shade/fog.hpp"

namespace softgl::shade {
namespace {

TEST(Fog, FactorsFollowTheThreeEquations) {
  FogState fog;
  fog.mode = FogMode::Linear;
  fog.start = 2.0f;
  fog.end = 10.0f;
  EXPECT_FLOAT_EQ(fog_factor(fog, 4.0f), 0.75f);  // (10 - 4) / 8
  EXPECT_FLOAT_EQ(fog_factor(fog, 1.0f), 1.0f);   // clamped
  EXPECT_FLOAT_EQ(fog_factor(fog, 12.0f), 0.0f);  // clamped
  fog.mode = FogMode::Exp;
  fog.density = 0.25f;
  EXPECT_FLOAT_EQ(fog_factor(fog, 4.0f), std::exp(-1.0f));
  fog.mode = FogMode::Exp2;
  EXPECT_FLOAT_EQ(fog_factor(fog, 4.0f), std::exp(-1.0f));  // (0.25 * 4)^2 = 1
  EXPECT_FLOAT_EQ(fog_factor(fog, 8.0f), std::exp(-4.0f));
}

TEST(Fog, EmptyLinearRangeUsesMesasScaleOfOne) {
  FogState fog;
  fog.mode = FogMode::Linear;
  fog.start = fog.end = 5.0f;
  EXPECT_FLOAT_EQ(fog_factor(fog, 4.5f), 0.5f);
  EXPECT_FLOAT_EQ(fog_factor(fog, 6.0f), 0.0f);
}

TEST(Fog, BlendsRgbTowardsTheFogColourAndKeepsAlpha) {
  FogState fog;
  fog.enabled = true;
  fog.mode = FogMode::Linear;
  fog.start = 0.0f;
  fog.end = 4.0f;
  fog.color = {0.0f, 0.0f, 1.0f, 0.0f};
  const glm::vec4 c = apply_fog(fog, {1.0f, 1.0f, 0.0f, 0.5f}, -1.0f);  // |z| = 1: f = 0.75
  EXPECT_FLOAT_EQ(c.r, 0.75f);
  EXPECT_FLOAT_EQ(c.b, 0.25f);
  EXPECT_FLOAT_EQ(c.a, 0.5f);
  fog.from_fragment_depth = false;  // the fog coordinate, 0: no fog at all
  EXPECT_EQ(apply_fog(fog, {1.0f, 1.0f, 0.0f, 0.5f}, -3.0f), glm::vec4(1.0f, 1.0f, 0.0f, 0.5f));
  fog.enabled = false;
  EXPECT_EQ(apply_fog(fog, {0.2f, 0.2f, 0.2f, 1.0f}, -3.0f), glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
}

}  // namespace
}  // namespace softgl::shade
