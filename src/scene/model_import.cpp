// load_model: any file Assimp 5.2.5 reads, as softgl meshes (indexed triangles, unit normals,
// GL materials). Assimp triangulates polygons, welds identical vertices, splits meshes by
// primitive type and bakes the node transforms into the vertices; softgl then drops points
// and lines, drops non-finite geometry and makes sure every vertex has a usable normal.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <fstream>
#include <system_error>
#include <utility>

#include "scene/declared_counts.hpp"
#include "scene/isolated_import.hpp"
#include "scene/material_import.hpp"
#include "scene/mesh_cleanup.hpp"
#include "scene/normals.hpp"
#include "scene/texture_import.hpp"
#include "softgl/error.hpp"
#include "softgl/mesh.hpp"

namespace softgl {

namespace {

std::string quoted(const std::filesystem::path& path) {
  return "'" + path.string() + "'";
}

// Assimp reports a missing file, a folder and a gzip file with messages that do not say what
// to do ("Unable to open file", "No suitable reader found"); check them first.
void check_model_file(const std::filesystem::path& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) {
    throw Error("cannot load model " + quoted(path) + ": no such file");
  }
  if (std::filesystem::is_directory(status)) {
    throw Error("cannot load model " + quoted(path) + ": it is a directory, not a model file");
  }
  if (std::filesystem::file_size(path, error) == 0 && !error) {
    throw Error("cannot load model " + quoted(path) + ": the file is empty");
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error("cannot load model " + quoted(path) + ": the file cannot be read");
  // The header of PLY and OFF files, for scene::impossible_declared_counts (1 MiB holds any
  // real header; a longer one is left to Assimp).
  std::string head(std::size_t{1} << 20, '\0');
  file.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(file.gcount()));
  // RFC 1952: every gzip member starts with the bytes 0x1f 0x8b.
  const bool gzip_magic = head.size() >= 2 && head[0] == '\x1f' && head[1] == '\x8b';
  if (gzip_magic || path.extension() == ".gz") {
    throw Error("cannot load model " + quoted(path) +
                ": it is gzip-compressed, which Assimp cannot read; decompress it first "
                "(gzip -dk " +
                path.string() + ")");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error) {
    if (const auto problem = scene::impossible_declared_counts(head, size, path)) {
      throw Error("cannot load model " + quoted(path) + ": " + *problem);
    }
  }
}

bool usable_normal(const glm::vec3& n) {
  const float length = glm::length(n);
  return std::isfinite(length) && length > 1e-12f;
}

// Keeps the file's normals where they are finite and non-zero (renormalised: GL assumes unit
// normals unless GL_NORMALIZE is on) and puts smooth normals (text slide 48) in place of the
// rest. Returns how many were replaced.
std::size_t repair_file_normals(Mesh& mesh) {
  std::vector<std::size_t> unusable;
  for (std::size_t v = 0; v < mesh.normals.size(); ++v) {
    if (usable_normal(mesh.normals[v])) {
      mesh.normals[v] = glm::normalize(mesh.normals[v]);
    } else {
      unusable.push_back(v);
    }
  }
  if (unusable.empty()) return 0;
  Mesh smooth = mesh;
  compute_smooth_normals(smooth);
  for (std::size_t v : unusable) mesh.normals[v] = smooth.normals[v];
  return unusable.size();
}

glm::vec4 finite_color(const aiColor4D& c) {
  glm::vec4 color(c.r, c.g, c.b, c.a);
  for (int k = 0; k < 4; ++k) color[k] = std::isfinite(color[k]) ? color[k] : 1.0f;
  return glm::clamp(color, 0.0f, 1.0f);
}

std::string count_of(std::size_t n, const char* what) {
  return std::to_string(n) + " " + what;
}

// One Assimp triangle mesh as a softgl Mesh; appends what it repaired to `warnings`.
Mesh convert_mesh(const aiScene& scene, const aiMesh& source, std::size_t mesh_index,
                  const ImportOptions& options, const std::filesystem::path& path,
                  std::vector<std::string>& warnings) {
  Mesh mesh;
  mesh.name = source.mName.length > 0 ? std::string(source.mName.C_Str())
                                      : "mesh " + std::to_string(mesh_index);
  const std::string label = "mesh '" + mesh.name + "'";
  for (unsigned v = 0; v < source.mNumVertices; ++v) {
    const aiVector3D& p = source.mVertices[v];
    mesh.positions.emplace_back(p.x, p.y, p.z);
    if (source.HasNormals()) {
      const aiVector3D& n = source.mNormals[v];
      mesh.normals.emplace_back(n.x, n.y, n.z);
    }
    if (source.HasVertexColors(0)) mesh.colors.push_back(finite_color(source.mColors[0][v]));
    if (source.HasTextureCoords(0)) {
      const aiVector3D& t = source.mTextureCoords[0][v];
      // Non-finite coordinates sample as 0 (the sampler is safe either way; this keeps the
      // mesh's data sane for every other user).
      mesh.texcoords.emplace_back(std::isfinite(t.x) ? t.x : 0.0f, std::isfinite(t.y) ? t.y : 0.0f);
    }
  }
  std::size_t skipped_faces = 0;  // points or lines that SortByPType left in a triangle mesh
  for (unsigned f = 0; f < source.mNumFaces; ++f) {
    const aiFace& face = source.mFaces[f];
    if (face.mNumIndices != 3) {
      ++skipped_faces;
      continue;
    }
    mesh.indices.insert(mesh.indices.end(), face.mIndices, face.mIndices + 3);
  }
  if (skipped_faces > 0) {
    warnings.push_back(label + ": dropped " + count_of(skipped_faces, "points and lines"));
  }

  const scene::CleanupResult cleanup = scene::drop_non_finite_triangles(mesh);
  if (cleanup.triangles_dropped > 0) {
    warnings.push_back(label + ": dropped " + count_of(cleanup.triangles_dropped, "triangles") +
                       " with NaN or infinite vertex positions");
  }
  if (mesh.normals.empty()) {
    scene::compute_creased_normals(mesh, options.crease_angle_degrees);
  } else if (const std::size_t replaced = repair_file_normals(mesh); replaced > 0) {
    warnings.push_back(label + ": replaced " + count_of(replaced, "zero or non-finite normals") +
                       " by smooth normals");
  }

  const aiMaterial* material = source.mMaterialIndex < scene.mNumMaterials
                                   ? scene.mMaterials[source.mMaterialIndex]
                                   : nullptr;
  scene::ImportedMaterial imported = scene::import_material(material);
  mesh.material = imported.material;
  mesh.material_name = std::move(imported.name);
  if (!mesh.texcoords.empty()) {
    scene::ImportedTexture texture = scene::import_texture(scene, material, path);
    mesh.texture = std::move(texture.texture);
    if (!texture.warning.empty()) warnings.push_back(label + ": " + texture.warning);
  }
  return mesh;
}

// Assimp's post-processing (assimp/postprocess.h). ValidateDataStructure turns corrupt files
// (faces without indices, indices out of range) into an error instead of a crash.
constexpr unsigned kImportFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_SortByPType | aiProcess_PreTransformVertices |
                                  aiProcess_ValidateDataStructure;

// Faces with no indices (a PLY face list of length 0) pass Assimp 5.2.5's validation and then
// abort the whole process in its triangulation (ai_assert "numOut != pMesh->mNumFaces"), so
// softgl removes them between reading and post-processing. The empty faces are swapped to the
// end of each face array and cut off by mNumFaces; the array's delete[] still frees them all.
std::size_t drop_empty_faces(aiScene& scene) {
  std::size_t dropped = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    aiMesh& mesh = *scene.mMeshes[m];
    unsigned kept = 0;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      if (mesh.mFaces[f].mNumIndices == 0) continue;
      if (kept != f) {
        std::swap(mesh.mFaces[kept].mNumIndices, mesh.mFaces[f].mNumIndices);
        std::swap(mesh.mFaces[kept].mIndices, mesh.mFaces[f].mIndices);
      }
      ++kept;
    }
    dropped += mesh.mNumFaces - kept;
    mesh.mNumFaces = kept;
  }
  return dropped;
}

}  // namespace

Model scene::read_with_assimp(const std::filesystem::path& path, const ImportOptions& options) {
  Assimp::Importer importer;
  // Read and validate first, repair what would abort Assimp's post-processing, then run it.
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_ValidateDataStructure);
  Model model;
  model.source = path;
  if (scene != nullptr) {
    // The scene belongs to the importer and is not const; Assimp only hands it out as such.
    if (const std::size_t empty = drop_empty_faces(const_cast<aiScene&>(*scene)); empty > 0) {
      model.warnings.push_back("dropped " + count_of(empty, "faces") + " with no vertices");
    }
    scene = importer.ApplyPostProcessing(kImportFlags);
  }
  if (scene == nullptr) {
    throw Error("cannot load model " + quoted(path) + ": " + importer.GetErrorString());
  }
  std::size_t dropped_meshes = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh& source = *scene->mMeshes[i];
    if ((source.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) {
      ++dropped_meshes;  // SortByPType gave points and lines meshes of their own
      continue;
    }
    Mesh mesh = convert_mesh(*scene, source, i, options, path, model.warnings);
    if (mesh.triangle_count() > 0) model.meshes.push_back(std::move(mesh));
  }
  if (dropped_meshes > 0) {
    model.warnings.push_back("dropped " + count_of(dropped_meshes, "meshes") +
                             " of points or lines (softgl renders triangles only)");
  }
  if (model.meshes.empty()) {
    std::string why = "it holds no triangles";
    for (const std::string& warning : model.warnings) why += "; " + warning;
    throw Error("cannot load model " + quoted(path) + ": " + why);
  }
  return model;
}

Model load_model(const std::filesystem::path& path, const ImportOptions& options) {
  // The pre-screen runs here in either case: its answers are cheap and need no isolation.
  check_model_file(path);
  return options.isolate ? scene::read_in_child(path, options)
                         : scene::read_with_assimp(path, options);
}

}  // namespace softgl
