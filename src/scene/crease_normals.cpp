// Creased smooth normals: each triangle corner averages only the faces around its vertex that
// are within the crease angle of the corner's own face, then corners of one vertex that got
// different normals are split into separate vertices. With 180 degrees every face counts and
// this is compute_smooth_normals (the text's Gouraud slide 48).
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "scene/normals.hpp"

namespace softgl::scene {

namespace {

// For every vertex, the triangles that use it, as one flat array (compressed rows).
struct VertexFaces {
  std::vector<std::uint32_t> start;  // faces of vertex v: faces[start[v] .. start[v + 1])
  std::vector<std::uint32_t> faces;
};

VertexFaces collect_vertex_faces(const Mesh& mesh) {
  VertexFaces vf;
  vf.start.assign(mesh.positions.size() + 1, 0);
  for (std::uint32_t index : mesh.indices) ++vf.start[index + 1];
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) vf.start[v + 1] += vf.start[v];
  vf.faces.resize(mesh.indices.size());
  std::vector<std::uint32_t> fill(vf.start.begin(), vf.start.end() - 1);
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    vf.faces[fill[mesh.indices[i]]++] = static_cast<std::uint32_t>(i / 3);
  }
  return vf;
}

glm::vec3 normalized_or(const glm::vec3& v, const glm::vec3& fallback) {
  const float length = glm::length(v);
  return (length > 0.0f && std::isfinite(length)) ? v / length : fallback;
}

}  // namespace

void compute_creased_normals(Mesh& mesh, float crease_angle_degrees) {
  if (crease_angle_degrees >= 180.0f) {
    compute_smooth_normals(mesh);
    return;
  }
  const std::vector<glm::vec3> weighted = weighted_face_normals(mesh);
  std::vector<glm::vec3> unit(weighted.size());
  for (std::size_t f = 0; f < weighted.size(); ++f) {
    unit[f] = normalized_or(weighted[f], glm::vec3(0.0f));  // zero: degenerate, no direction
  }
  const float min_cos = std::cos(glm::radians(std::max(crease_angle_degrees, 0.0f)));
  const VertexFaces vf = collect_vertex_faces(mesh);
  const std::size_t original_count = mesh.positions.size();
  mesh.normals.assign(original_count, glm::vec3(0.0f));
  std::vector<bool> assigned(original_count, false);
  // Vertices split off vertex v: split_of[v] lists their indices, to reuse for equal normals.
  std::vector<std::vector<std::uint32_t>> split_of(original_count);

  for (std::size_t corner = 0; corner < mesh.indices.size(); ++corner) {
    const std::uint32_t v = mesh.indices[corner];
    const glm::vec3& own = unit[corner / 3];
    glm::vec3 sum(0.0f);
    for (std::uint32_t i = vf.start[v]; i < vf.start[v + 1]; ++i) {
      const std::uint32_t f = vf.faces[i];
      // A degenerate corner (own == 0) takes every face: it has no crease of its own.
      if (own == glm::vec3(0.0f) || glm::dot(unit[f], own) >= min_cos) sum += weighted[f];
    }
    const glm::vec3 normal = normalized_or(sum, glm::vec3(0.0f, 0.0f, 1.0f));
    if (!assigned[v]) {
      mesh.normals[v] = normal;
      assigned[v] = true;
      continue;
    }
    // Equal up to rounding: the corners lie on the same smooth side of every crease.
    constexpr float kSameNormalCos = 0.99999f;
    if (glm::dot(mesh.normals[v], normal) >= kSameNormalCos) continue;
    std::uint32_t target = 0;
    bool found = false;
    for (std::uint32_t s : split_of[v]) {
      if (glm::dot(mesh.normals[s], normal) >= kSameNormalCos) {
        target = s;
        found = true;
        break;
      }
    }
    if (!found) {
      target = static_cast<std::uint32_t>(mesh.positions.size());
      mesh.positions.push_back(mesh.positions[v]);
      mesh.normals.push_back(normal);
      if (!mesh.colors.empty()) mesh.colors.push_back(mesh.colors[v]);
      if (!mesh.texcoords.empty()) mesh.texcoords.push_back(mesh.texcoords[v]);
      split_of[v].push_back(target);
    }
    mesh.indices[corner] = target;
  }
  for (std::size_t v = 0; v < original_count; ++v) {
    if (!assigned[v]) mesh.normals[v] = glm::vec3(0.0f, 0.0f, 1.0f);  // in no face
  }
}

}  // namespace softgl::scene
