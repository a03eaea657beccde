#pragma once
// Small helpers to push raw vertex data through softgl::draw in tests.
#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cstdint>
#include <vector>

#include "softgl/pipeline.hpp"

namespace softgl::test {

struct Vertices {
  std::vector<glm::vec4> positions;
  std::vector<glm::vec4> colors;
  std::vector<glm::vec3> normals;
};

inline DrawStats draw_vertices(Framebuffer& fb, const DrawState& state, PrimitiveType type,
                               const Vertices& v, std::span<const std::uint32_t> indices = {}) {
  DrawCall call;
  call.primitive = type;
  call.state = &state;
  call.vertices.positions = {&v.positions[0].x, 4, sizeof(glm::vec4), v.positions.size()};
  if (!v.colors.empty())
    call.vertices.colors = {&v.colors[0].x, 4, sizeof(glm::vec4), v.colors.size()};
  if (!v.normals.empty())
    call.vertices.normals = {&v.normals[0].x, 3, sizeof(glm::vec3), v.normals.size()};
  call.vertices.vertex_count = v.positions.size();
  call.vertices.indices = indices;
  DrawStats stats;
  draw(call, fb, &stats);
  return stats;
}

// A state drawing straight in normalised device coordinates onto the whole framebuffer.
inline DrawState ndc_state(const Framebuffer& fb) {
  DrawState s;
  s.viewport = {0, 0, fb.width(), fb.height()};
  return s;
}

// body() once on each SIMD target the build compiled that the machine can execute (AVX-512,
// AVX2, SSE4, ...), each as the only one Highway's dispatch may pick; the machine's own
// choice restored after, however the body ends.
template <class Body>
void for_each_simd_target(const Body& body) {
  struct BackToTheMachinesTargets {
    ~BackToTheMachinesTargets() { hwy::SetSupportedTargetsForTest(0); }
  } restore;
  const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  for (const std::int64_t target : targets) {
    SCOPED_TRACE(hwy::TargetName(target));
    hwy::SetSupportedTargetsForTest(target);
    body();
  }
}

inline std::size_t count_pixels_not(const Framebuffer& fb, std::uint32_t background) {
  std::size_t n = 0;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x) n += fb.pixel(x, y) != background;
  return n;
}

}  // namespace softgl::test
