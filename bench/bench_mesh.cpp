#include "bench_mesh.hpp"

#include <cmath>
#include <fstream>
#include <numbers>

#include "softgl/error.hpp"
#include "softgl/mesh.hpp"

namespace softgl::bench {

void write_bench_mesh(const BenchMesh& mesh, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error("cannot write " + path.string());
  const std::uint32_t counts[2] = {static_cast<std::uint32_t>(mesh.positions.size()),
                                   static_cast<std::uint32_t>(mesh.indices.size())};
  const float sphere[4] = {mesh.center.x, mesh.center.y, mesh.center.z, mesh.radius};
  out.write("SGMESH1\n", 8);
  out.write(reinterpret_cast<const char*>(counts), sizeof counts);
  out.write(reinterpret_cast<const char*>(sphere), sizeof sphere);
  out.write(reinterpret_cast<const char*>(mesh.positions.data()),
            static_cast<std::streamsize>(mesh.positions.size() * sizeof(glm::vec3)));
  out.write(reinterpret_cast<const char*>(mesh.normals.data()),
            static_cast<std::streamsize>(mesh.normals.size() * sizeof(glm::vec3)));
  out.write(reinterpret_cast<const char*>(mesh.indices.data()),
            static_cast<std::streamsize>(mesh.indices.size() * sizeof(std::uint32_t)));
  if (!out) throw Error("cannot write " + path.string());
}

BenchMesh make_sphere(std::size_t triangles) {
  // rings * segments * 2 >= triangles with segments = 2 * rings.
  const auto rings = static_cast<std::uint32_t>(std::ceil(std::sqrt(triangles / 4.0)));
  const std::uint32_t segments = 2 * rings;
  BenchMesh m;
  for (std::uint32_t r = 0; r <= rings; ++r) {
    const double theta = std::numbers::pi * r / rings;
    for (std::uint32_t s = 0; s <= segments; ++s) {
      const double phi = 2.0 * std::numbers::pi * s / segments;
      const glm::vec3 p(static_cast<float>(std::sin(theta) * std::cos(phi)),
                        static_cast<float>(std::cos(theta)),
                        static_cast<float>(std::sin(theta) * std::sin(phi)));
      m.positions.push_back(p);
      m.normals.push_back(p);
    }
  }
  for (std::uint32_t r = 0; r < rings; ++r) {
    for (std::uint32_t s = 0; s < segments; ++s) {
      const std::uint32_t a = r * (segments + 1) + s, b = a + segments + 1;
      // Counter-clockwise seen from outside.
      m.indices.insert(m.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
  }
  m.radius = 1.0f;
  return m;
}

BenchMesh make_tiny_triangles(std::size_t count, float pixel) {
  BenchMesh m;
  // A grid of cells over the plane [-16/9, 16/9] x [-1, 1]; one triangle per cell.
  const auto columns = static_cast<std::size_t>(std::ceil(std::sqrt(count * 16.0 / 9.0)));
  const std::size_t rows = (count + columns - 1) / columns;
  for (std::size_t i = 0; i < count; ++i) {
    const float x = -16.0f / 9.0f + (static_cast<float>(i % columns) + 0.5f) * (32.0f / 9.0f) /
                                        static_cast<float>(columns);
    const float y =
        -1.0f + (static_cast<float>(i / columns) + 0.5f) * 2.0f / static_cast<float>(rows);
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(),
                       {{x, y, 0.0f}, {x + pixel, y, 0.0f}, {x, y + pixel, 0.0f}});
    for (int k = 0; k < 3; ++k) m.normals.emplace_back(0.0f, 0.0f, 1.0f);
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
  }
  m.radius = 1.0f;
  return m;
}

BenchMesh make_layers(int layers) {
  BenchMesh m;
  for (int layer = 0; layer < layers; ++layer) {
    // Back to front: layer 0 is the farthest. Each layer is two triangles a little larger than
    // the frame, tilted so that the lighting varies across it.
    const float z = -0.8f + 1.6f * static_cast<float>(layer) / static_cast<float>(layers);
    const float tilt = 0.15f * static_cast<float>(layer % 3 - 1);
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    const glm::vec3 corners[4] = {{-2.0f, -1.2f, z - tilt},
                                  {2.0f, -1.2f, z + tilt},
                                  {2.0f, 1.2f, z + tilt},
                                  {-2.0f, 1.2f, z - tilt}};
    const glm::vec3 n =
        glm::normalize(glm::cross(corners[1] - corners[0], corners[3] - corners[0]));
    for (const glm::vec3& c : corners) {
      m.positions.push_back(c);
      m.normals.push_back(n);
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  m.radius = 1.0f;
  return m;
}

BenchMesh from_model(const std::filesystem::path& path) {
  const Model model = load_model(path);
  BenchMesh m;
  for (const Mesh& mesh : model.meshes) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), mesh.positions.begin(), mesh.positions.end());
    m.normals.insert(m.normals.end(), mesh.normals.begin(), mesh.normals.end());
    for (const std::uint32_t i : mesh.indices) m.indices.push_back(base + i);
  }
  const Bounds bounds = model.bounds();
  m.center = bounds.center();
  m.radius = bounds.radius();
  return m;
}

}  // namespace softgl::bench
