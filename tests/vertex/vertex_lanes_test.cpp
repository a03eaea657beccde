// The SIMD vertex loop (vertex_lanes.hpp) against process_vertex, one vertex at a time, on
// random vertices and random states: positions, eye positions, normals and texture
// coordinates are the same bits; lit colours within 2e-5 (the highlight's exp/log against
// std::pow, a few float ulps); every lane of a partial last vector and any start offset;
// packed, explicitly strided and interleaved arrays.
#include <gtest/gtest.h>

#include <bit>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <vector>

#include "vertex/vertex_lanes.hpp"
#include "vertex/vertex_processing.hpp"

namespace softgl::vertex {
namespace {

struct RandomDraw {
  std::vector<float> positions, normals, colors, texcoords;
  std::vector<float> interleaved;  // positions and normals in one buffer (Layout::Interleaved)
  VertexStream stream;
  DrawState state;
};

float uniform(std::mt19937& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

AttributeArray array_of(const std::vector<float>& data, int size, std::size_t count) {
  AttributeArray a;
  a.data = data.data();
  a.size = size;
  a.count = count;
  return a;
}

// `count` random vertices, with or without colour, normal and texture arrays, under a random
// modelview (rotation, non-uniform scale, translation), perspective projection and texture
// matrix.
void make_draw(std::mt19937& rng, std::size_t count, RandomDraw& d) {
  const int position_size = 3 + static_cast<int>(rng() % 2);
  for (std::size_t i = 0; i < count; ++i) {
    for (int c = 0; c < position_size; ++c) {
      d.positions.push_back(c == 3 ? uniform(rng, 0.5f, 2.0f) : uniform(rng, -3.0f, 3.0f));
    }
    for (int c = 0; c < 3; ++c) d.normals.push_back(uniform(rng, -1.0f, 1.0f));
    for (int c = 0; c < 4; ++c) d.colors.push_back(uniform(rng, 0.0f, 1.0f));
    for (int c = 0; c < 2; ++c) d.texcoords.push_back(uniform(rng, -2.0f, 2.0f));
  }
  d.stream.positions = array_of(d.positions, position_size, count);
  if (rng() % 4 != 0) d.stream.normals = array_of(d.normals, 3, count);
  // The loop loads whole vectors of packed 3- and 4-component arrays at once, and takes every
  // other layout a lane at a time: packed (stride 0 or its own size given) or interleaved.
  switch (rng() % 3) {
    case 0:
      break;
    case 1:
      d.stream.positions.stride = sizeof(float) * static_cast<std::size_t>(position_size);
      d.stream.normals.stride = 3 * sizeof(float);
      break;
    default: {
      const std::size_t floats = static_cast<std::size_t>(position_size) + 3;
      for (std::size_t i = 0; i < count; ++i) {
        for (int c = 0; c < position_size; ++c) {
          d.interleaved.push_back(d.positions[i * static_cast<std::size_t>(position_size) + c]);
        }
        for (int c = 0; c < 3; ++c) d.interleaved.push_back(d.normals[3 * i + c]);
      }
      d.stream.positions.data = d.interleaved.data();
      d.stream.positions.stride = floats * sizeof(float);
      if (!d.stream.normals.empty()) {
        d.stream.normals.data = d.interleaved.data() + position_size;
        d.stream.normals.stride = floats * sizeof(float);
      }
      break;
    }
  }
  if (rng() % 2 != 0) d.stream.colors = array_of(d.colors, 4, count);
  if (rng() % 2 != 0) d.stream.texcoords = array_of(d.texcoords, 2, count);
  d.stream.vertex_count = count;
  d.stream.current_normal = glm::normalize(glm::vec3(0.3f, -0.2f, 0.9f));
  d.stream.current_color = glm::vec4(0.9f, 0.4f, 0.2f, 0.7f);

  glm::mat4 mv = glm::translate(glm::mat4(1.0f), glm::vec3(uniform(rng, -1, 1), 0.5f, -6.0f));
  mv = glm::rotate(mv, uniform(rng, 0.0f, 6.0f), glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
  mv = glm::scale(mv, glm::vec3(uniform(rng, 0.5f, 2.0f), 1.0f, uniform(rng, 0.5f, 2.0f)));
  d.state.modelview = mv;
  d.state.projection = glm::perspective(0.8f, 1.5f, 0.5f, 40.0f);
  d.state.texture_matrix = glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(0.0f, 0.0f, 1.0f));
  d.state.normalize = rng() % 2 != 0;
  // Texturing makes the loop write texture coordinates (needs_second_varyings); the loop
  // reads no texels, so any texture object serves.
  static const Texture2D any_texture;
  if (rng() % 2 != 0) d.state.texture.texture = &any_texture;
}

// A random lighting state of the kind LightingConstants covers: 1-8 lights, directional or
// positional with random attenuation, random materials and shininess (0 included).
void make_lighting(std::mt19937& rng, LightingState& light) {
  const int lights = 1 + static_cast<int>(rng() % kMaxLights);
  for (int i = 0; i < lights; ++i) {
    Light& l = light.lights[(i * 3) % kMaxLights];
    l.enabled = true;
    const bool positional = rng() % 2 != 0;
    l.position = glm::vec4(uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5),
                           positional ? uniform(rng, 0.5f, 2.0f) : 0.0f);
    l.ambient = glm::vec4(uniform(rng, 0, 0.3f), uniform(rng, 0, 0.3f), 0.1f, 1.0f);
    l.diffuse = glm::vec4(uniform(rng, 0, 1), uniform(rng, 0, 1), uniform(rng, 0, 1), 1.0f);
    l.specular = glm::vec4(uniform(rng, 0, 1), 1.0f, uniform(rng, 0, 1), 1.0f);
    if (positional) {
      l.constant_attenuation = uniform(rng, 0.2f, 1.0f);
      l.linear_attenuation = uniform(rng, 0.0f, 0.2f);
      l.quadratic_attenuation = uniform(rng, 0.0f, 0.05f);
    }
  }
  for (Material* m : {&light.front, &light.back}) {
    m->ambient = glm::vec4(uniform(rng, 0, 1), uniform(rng, 0, 1), uniform(rng, 0, 1), 1.0f);
    m->diffuse = glm::vec4(uniform(rng, 0, 1), uniform(rng, 0, 1), 0.5f, uniform(rng, 0, 1));
    m->specular = glm::vec4(uniform(rng, 0, 1), uniform(rng, 0, 1), uniform(rng, 0, 1), 1.0f);
    m->emission = glm::vec4(0.05f, 0.0f, uniform(rng, 0, 0.1f), 1.0f);
    // Zero, a whole number (the lanes' powering by squares) or any other value (exp and log).
    const unsigned kind = rng() % 5;
    m->shininess = kind == 0   ? 0.0f
                   : kind <= 2 ? static_cast<float>(1 + rng() % 128)
                               : uniform(rng, 1.0f, 128.0f);
  }
  light.local_viewer = rng() % 2 != 0;
  light.two_sided = rng() % 2 != 0;
}

void expect_same_bits(const glm::vec4& lanes, const glm::vec4& scalar, const char* what,
                      std::size_t i) {
  for (int c = 0; c < 4; ++c) {
    ASSERT_EQ(std::bit_cast<std::uint32_t>(lanes[c]), std::bit_cast<std::uint32_t>(scalar[c]))
        << what << " component " << c << " of vertex " << i << ": " << lanes[c] << " vs "
        << scalar[c];
  }
}

void expect_near(const glm::vec4& lanes, const glm::vec4& scalar, const char* what, std::size_t i) {
  for (int c = 0; c < 4; ++c) {
    ASSERT_NEAR(lanes[c], scalar[c], 2e-5f) << what << " component " << c << " of vertex " << i;
  }
}

// Runs the loop on [begin, count) and compares every vertex with process_vertex.
void compare(const RandomDraw& d, const shade::LightingConstants* lighting, std::size_t begin) {
  const std::size_t count = d.stream.vertex_count;
  const VertexTransforms transforms = make_transforms(d.state);
  // Every vertex starts as an earlier draw's: a draw that does not read the second part of
  // the varyings must leave it so (needs_second_varyings), one that reads it must write it.
  ClipVertex earlier;
  earlier.varyings.back_color = glm::vec4(-7.0f);
  earlier.varyings.texcoord = glm::vec4(-8.0f);
  earlier.varyings.front_secondary = earlier.varyings.back_secondary = glm::vec3(-9.0f);
  std::vector<ClipVertex> lanes(count, earlier);
  process_vertices_lanes(d.state, transforms, lighting, d.stream, begin, count, lanes.data(), {});
  const bool second = needs_second_varyings(d.state);
  for (std::size_t i = begin; i < count; ++i) {
    const ClipVertex scalar = process_vertex(d.state, transforms, d.stream, i);
    const Varyings &a = lanes[i].varyings, &b = scalar.varyings;
    expect_same_bits(lanes[i].clip, scalar.clip, "clip", i);
    expect_same_bits(glm::vec4(a.eye_position, 0), glm::vec4(b.eye_position, 0), "eye", i);
    expect_same_bits(glm::vec4(a.eye_normal, 0), glm::vec4(b.eye_normal, 0), "normal", i);
    if (lighting == nullptr) {
      expect_same_bits(a.front_color, b.front_color, "colour", i);
    } else {
      expect_near(a.front_color, b.front_color, "lit colour", i);
    }
    if (!second) {
      const Varyings& untouched = earlier.varyings;
      expect_same_bits(a.back_color, untouched.back_color, "unread back colour", i);
      expect_same_bits(a.texcoord, untouched.texcoord, "unread texcoord", i);
      ASSERT_EQ(a.front_secondary, untouched.front_secondary);
      ASSERT_EQ(a.back_secondary, untouched.back_secondary);
      continue;
    }
    expect_same_bits(a.texcoord, b.texcoord, "texcoord", i);
    if (lighting == nullptr) {
      expect_same_bits(a.back_color, b.back_color, "back colour", i);
    } else {
      expect_near(a.back_color, b.back_color, "lit back colour", i);
    }
    ASSERT_EQ(a.front_secondary, glm::vec3(0.0f));
    ASSERT_EQ(a.back_secondary, glm::vec3(0.0f));
  }
}

TEST(VertexLanes, UnlitVerticesAreTheSameBitsAsPerVertex) {
  std::mt19937 rng(11);
  for (int round = 0; round < 60; ++round) {
    RandomDraw d;
    make_draw(rng, 1 + rng() % 70, d);  // partial last vectors of every lane count
    compare(d, nullptr, rng() % 3 == 0 ? rng() % d.stream.vertex_count : 0);
  }
}

TEST(VertexLanes, LitVerticesMatchEvaluateLighting) {
  std::mt19937 rng(23);
  for (int round = 0; round < 200; ++round) {
    RandomDraw d;
    make_draw(rng, 1 + rng() % 70, d);
    d.state.lighting = true;
    d.state.shading = ShadingModel::Gouraud;
    make_lighting(rng, d.state.light);
    shade::LightingConstants constants;
    ASSERT_TRUE(shade::make_lighting_constants(d.state.light, constants));
    compare(d, &constants, rng() % 3 == 0 ? rng() % d.stream.vertex_count : 0);
  }
}

// The outcodes and window vertices the loop makes in the same pass are screen_vertex's, for
// vertices inside, beyond the guard band, behind the eye, on planes, huge, infinite and NaN,
// with and without user clip planes.
TEST(VertexLanes, OutcodesAndWindowVerticesAreScreenVertexs) {
  std::mt19937 rng(31);
  const float specials[] = {0.0f,  -0.0f,    1.0f,      -1.0f, 1e30f,  -1e30f,
                            3e38f, INFINITY, -INFINITY, NAN,   1e-30f, 2.5f};
  for (int round = 0; round < 100; ++round) {
    const std::size_t count = 1 + rng() % 70;
    std::vector<float> positions;
    for (std::size_t i = 0; i < count * 4; ++i) {
      const bool special = rng() % 6 == 0;
      positions.push_back(special ? specials[rng() % std::size(specials)]
                                  : uniform(rng, -3.0f, 3.0f) + (i % 4 == 3 ? 1.0f : 0.0f));
    }
    DrawState state;  // identity matrices: the positions are the clip coordinates
    VertexStream stream;
    stream.positions = array_of(positions, 4, count);
    stream.vertex_count = count;
    ScreenMapping mapping;
    mapping.planes.guard = {uniform(rng, 1.0f, 3.0f), uniform(rng, 1.0f, 3.0f)};
    if (rng() % 2 != 0) {
      mapping.planes.user_enabled = 0b101;
      mapping.planes.user[0] = {0.3f, -1.0f, 0.2f, 0.5f};
      mapping.planes.user[2] = {-1.0f, 0.0f, 0.4f, 1.0f};
    }
    mapping.viewport = {{uniform(rng, 0, 900), uniform(rng, 0, 700)},
                        {uniform(rng, 10, 900), uniform(rng, 10, 700)},
                        uniform(rng, 0.0f, 0.5f),
                        uniform(rng, 0.25f, 0.75f)};
    mapping.max_window_coordinate = rng() % 2 != 0 ? 2097152.0f : 1500.0f;
    std::vector<ClipVertex> out(count);
    std::vector<clip::VertexCodes> codes(count);
    std::vector<WindowVertex> window(count);
    process_vertices_lanes(state, make_transforms(state), nullptr, stream, 0, count, out.data(),
                           {&mapping, codes.data(), window.data()});
    for (std::size_t i = 0; i < count; ++i) {
      clip::VertexCodes expected_code;
      WindowVertex expected_window;
      screen_vertex(mapping, out[i], expected_code, expected_window);
      const clip::VertexCodes& code = codes[i];
      ASSERT_EQ(code.valid, expected_code.valid) << i;
      ASSERT_EQ(code.view_volume, expected_code.view_volume) << i;
      ASSERT_EQ(code.guard_band, expected_code.guard_band) << i;
      ASSERT_EQ(code.user, expected_code.user) << i;
      ASSERT_EQ(code.windowed, expected_code.windowed) << i;
      if (!code.windowed) continue;
      expect_same_bits(glm::vec4(window[i].xy, window[i].z, window[i].inv_w),
                       glm::vec4(expected_window.xy, expected_window.z, expected_window.inv_w),
                       "window", i);
      ASSERT_EQ(window[i].varyings, &out[i].varyings);
      ASSERT_EQ(window[i].front_color, out[i].varyings.front_color);  // the span loop's copies
      ASSERT_EQ(window[i].eye_position, out[i].varyings.eye_position);
      ASSERT_EQ(window[i].eye_normal, out[i].varyings.eye_normal);
    }
  }
}

TEST(VertexLanes, ConstantsLeaveOutWhatTheyDoNotCover) {
  shade::LightingConstants constants;
  LightingState light;
  light.lights[0].enabled = true;
  EXPECT_TRUE(shade::make_lighting_constants(light, constants));
  LightingState spot = light;
  spot.lights[0].spot_cutoff_degrees = 30.0f;
  EXPECT_FALSE(shade::make_lighting_constants(spot, constants));
  LightingState material = light;
  material.color_material = true;
  EXPECT_FALSE(shade::make_lighting_constants(material, constants));
  LightingState reflection = light;
  reflection.specular_model = SpecularModel::Phong;
  EXPECT_FALSE(shade::make_lighting_constants(reflection, constants));
  LightingState term = light;
  term.term = LightingTerm::Diffuse;
  EXPECT_FALSE(shade::make_lighting_constants(term, constants));
}

}  // namespace
}  // namespace softgl::vertex
