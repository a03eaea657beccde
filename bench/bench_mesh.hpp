#pragma once
// The mesh file the whole-frame benchmark reads (bench/gl/frame_bench.c): one indexed triangle
// list, written by bench_scenes. Little-endian, native floats:
//   "SGMESH1\n"  8 bytes
//   uint32 vertex_count, uint32 index_count
//   float center[3], float radius         the sphere the camera frames
//   float positions[vertex_count][3], float normals[vertex_count][3]
//   uint32 indices[index_count]
#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <vector>

namespace softgl::bench {

struct BenchMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;
  glm::vec3 center{0.0f};
  float radius = 1.0f;
};

void write_bench_mesh(const BenchMesh& mesh, const std::filesystem::path& path);

// A UV sphere of radius 1 with at least `triangles` triangles (rings x segments x 2).
BenchMesh make_sphere(std::size_t triangles);
// `count` separate triangles of about `pixel` world units each, scattered over a 16:9 plane
// that the camera frames: the geometry-bound scene.
BenchMesh make_tiny_triangles(std::size_t count, float pixel);
// `layers` pairs of large triangles covering the frame, back to front (each passes the depth
// test, so every layer is shaded): the fill-bound scene.
BenchMesh make_layers(int layers);
// Every mesh of a model file merged into one, as softgl's importer reads it.
BenchMesh from_model(const std::filesystem::path& path);

}  // namespace softgl::bench
