// Removal of non-finite geometry from imported meshes (see mesh_cleanup.hpp).
#include "scene/mesh_cleanup.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace softgl::scene {

namespace {

bool is_finite(const glm::vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

}  // namespace

CleanupResult drop_non_finite_triangles(Mesh& mesh) {
  CleanupResult result;
  std::vector<std::uint32_t> kept_indices;
  kept_indices.reserve(mesh.indices.size());
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    if (is_finite(mesh.positions[a]) && is_finite(mesh.positions[b]) &&
        is_finite(mesh.positions[c])) {
      kept_indices.insert(kept_indices.end(), {a, b, c});
    } else {
      ++result.triangles_dropped;
    }
  }

  // Renumber the vertices still in use, in their original order.
  constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> new_index(mesh.positions.size(), kUnused);
  for (std::uint32_t index : kept_indices) new_index[index] = 0;
  std::uint32_t next = 0;
  for (std::size_t v = 0; v < new_index.size(); ++v) {
    if (new_index[v] == kUnused) continue;
    new_index[v] = next;
    mesh.positions[next] = mesh.positions[v];
    if (v < mesh.normals.size()) mesh.normals[next] = mesh.normals[v];
    if (v < mesh.colors.size()) mesh.colors[next] = mesh.colors[v];
    if (v < mesh.texcoords.size()) mesh.texcoords[next] = mesh.texcoords[v];
    ++next;
  }
  result.vertices_dropped = mesh.positions.size() - next;
  mesh.positions.resize(next);
  if (!mesh.normals.empty()) mesh.normals.resize(next);
  if (!mesh.colors.empty()) mesh.colors.resize(next);
  if (!mesh.texcoords.empty()) mesh.texcoords.resize(next);
  for (std::uint32_t& index : kept_indices) index = new_index[index];
  mesh.indices = std::move(kept_indices);
  return result;
}

}  // namespace softgl::scene
