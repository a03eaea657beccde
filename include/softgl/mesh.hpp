#pragma once
// Triangle meshes as softgl renders them, and their import from model files (Assimp).
#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "softgl/lighting.hpp"
#include "softgl/texture.hpp"

namespace softgl {

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  bool empty = true;

  void extend(const glm::vec3& p);
  void extend(const Bounds& other);
  glm::vec3 center() const { return (min + max) * 0.5f; }
  float radius() const { return empty ? 0.0f : glm::length(max - min) * 0.5f; }
};

// One mesh of a model: an indexed triangle list with per-vertex normals (always present after
// import: computed where the file has none) and optional per-vertex colours.
struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;    // one per position, unit length
  std::vector<glm::vec4> colors;     // empty, or one per position
  std::vector<glm::vec2> texcoords;  // empty, or one per position (t = 0 at the image's bottom)
  // The diffuse (base colour) texture of the mesh's material, decoded, with its mipmaps; null
  // when the material has none or it could not be read (Model::warnings says why).
  std::shared_ptr<const Texture2D> texture;
  std::vector<std::uint32_t> indices;  // three per triangle
  Material material{};
  std::string material_name;

  std::size_t triangle_count() const { return indices.size() / 3; }
  Bounds bounds() const;
};

struct Model {
  std::filesystem::path source;
  std::vector<Mesh> meshes;
  // What import dropped or repaired (non-finite positions, unusable normals, points and lines),
  // one sentence each, for the CLI to print; empty when the file was used as it is.
  std::vector<std::string> warnings;

  std::size_t vertex_count() const;
  std::size_t triangle_count() const;
  Bounds bounds() const;
};

struct ImportOptions {
  // Faces meeting at a vertex at more than this angle keep separate normals when smooth
  // normals are computed (180: always average, the text's Gouraud slide).
  float crease_angle_degrees = 180.0f;

  // Run Assimp in a child process (POSIX fork and a pipe; Linux only), so that a crash, an
  // abort or a hang inside one of its readers, which hostile files still cause in Assimp
  // 5.2.5 (docs/ROBUSTNESS.md), becomes a softgl::Error instead of ending the program: "the
  // importer crashed (SIGSEGV) while reading it". The Model is the same as without it; it
  // costs a fork and a copy of the model through the pipe. Off by default: a library that
  // forks inside its caller's program is a surprise (the child is a copy of the whole
  // process, its threads aside; it only imports and leaves with _exit, running none of the
  // caller's code). The `softgl` commands turn it on. The child's stdout and stderr go to
  // /dev/null.
  bool isolate = false;
  // With isolate: how long the child may take, in seconds, before it is killed (SIGKILL) and
  // load_model throws "the importer took longer than N s; stopped". 0: no limit. Ignored
  // without isolate (a hang in this process cannot be stopped).
  double time_limit_seconds = 0.0;
};

// Reads OBJ, STL, PLY, glTF 2.0, 3DS and every other format Assimp knows. Node transforms are
// applied; points and lines in the file are dropped. Throws softgl::Error naming the file and
// the problem when it cannot be read or holds no triangles (and, with options.isolate, when
// the importer crashes or runs out of time).
Model load_model(const std::filesystem::path& path, const ImportOptions& options = {});

// The text's Gouraud slide (48): a vertex normal is the normalised sum of the normals of the
// faces around it. Faces are weighted by their area (the cross product's length), which
// keeps slivers from dominating; degenerate faces add nothing. Vertices in no face get +Z.
void compute_smooth_normals(Mesh& mesh);

}  // namespace softgl
