// The isolated import's answer format (model_serialization.hpp). Encoding writes the fields in
// one fixed order; decoding reads them in the same order through StreamReader, which checks
// every read against what is left.
#include "scene/model_serialization.hpp"

#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <type_traits>
#include <vector>

#include "softgl/error.hpp"

namespace softgl::scene {

namespace {

constexpr char kMagic[4] = {'S', 'G', 'L', 'M'};
constexpr std::uint32_t kNoTexture = std::numeric_limits<std::uint32_t>::max();
// magic, version, kind, payload length
constexpr std::size_t kHeaderSize = sizeof kMagic + 4 + 1 + 8;

class StreamWriter {
 public:
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void put_count(std::size_t n) { put(static_cast<std::uint64_t>(n)); }
  void put_string(std::string_view s) {
    put_count(s.size());
    out_.append(s);
  }
  template <typename T>
  void put_array(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put_count(values.size());
    out_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class StreamReader {
 public:
  explicit StreamReader(std::string_view bytes) : bytes_(bytes) {}

  template <typename T>
  T get(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T), what);
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof value);
    pos_ += sizeof value;
    return value;
  }
  // An element count, checked against the bytes left before anything is allocated for it.
  std::size_t get_count(std::size_t element_size, const char* what) {
    const auto n = get<std::uint64_t>(what);
    if (n > (bytes_.size() - pos_) / element_size) {
      fail(std::string(what) + " claims " + std::to_string(n) + " elements of " +
           std::to_string(element_size) + " bytes but only " +
           std::to_string(bytes_.size() - pos_) + " bytes are left");
    }
    return static_cast<std::size_t>(n);
  }
  std::string get_string(const char* what) {
    const std::size_t n = get_count(1, what);
    std::string s(bytes_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  template <typename T>
  std::vector<T> get_array(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t n = get_count(sizeof(T), what);
    std::vector<T> values(n);
    if (n > 0) std::memcpy(values.data(), bytes_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return values;
  }
  // An enum stored as one byte, which must name one of its `count` values.
  template <typename E>
  E get_enum(int count, const char* what) {
    const auto raw = get<std::uint8_t>(what);
    if (raw >= count) fail(std::string(what) + " has the unknown value " + std::to_string(raw));
    return static_cast<E>(raw);
  }
  std::size_t left() const { return bytes_.size() - pos_; }
  std::size_t position() const { return pos_; }

  [[noreturn]] void fail(const std::string& why) const {
    throw Error("byte " + std::to_string(pos_) + ": " + why);
  }

 private:
  void need(std::size_t n, const char* what) const {
    if (left() < n) {
      fail(std::string("the stream ends inside ") + what + " (" + std::to_string(n) +
           " bytes wanted, " + std::to_string(left()) + " left)");
    }
  }

  std::string_view bytes_;
  std::size_t pos_ = 0;
};

void put_material(StreamWriter& out, const Material& m) {
  for (const glm::vec4& v : {m.ambient, m.diffuse, m.specular, m.emission}) out.put(v);
  out.put(m.shininess);
}

Material get_material(StreamReader& in) {
  Material m;
  m.ambient = in.get<glm::vec4>("a material's ambient colour");
  m.diffuse = in.get<glm::vec4>("a material's diffuse colour");
  m.specular = in.get<glm::vec4>("a material's specular colour");
  m.emission = in.get<glm::vec4>("a material's emission");
  m.shininess = in.get<float>("a material's shininess");
  return m;
}

void put_texture(StreamWriter& out, const Texture2D& t) {
  out.put(static_cast<std::uint8_t>(t.format));
  out.put(static_cast<std::uint8_t>(t.min_filter));
  out.put(static_cast<std::uint8_t>(t.mag_filter));
  out.put(static_cast<std::uint8_t>(t.wrap_s));
  out.put(static_cast<std::uint8_t>(t.wrap_t));
  out.put(t.border_color);
  out.put(t.min_lod);
  out.put(t.max_lod);
  out.put(static_cast<std::int32_t>(t.base_level));
  out.put(static_cast<std::int32_t>(t.max_level));
  out.put_count(t.levels.size());
  for (const TextureImage& level : t.levels) {
    out.put(static_cast<std::int32_t>(level.width));
    out.put(static_cast<std::int32_t>(level.height));
    out.put_array(level.texels);
  }
}

// The smallest encoded texture level: width, height and an empty texel array.
constexpr std::size_t kMinLevelSize = 4 + 4 + 8;

std::shared_ptr<const Texture2D> get_texture(StreamReader& in) {
  auto t = std::make_shared<Texture2D>();
  t->format = in.get_enum<TextureFormat>(6, "a texture's format");
  t->min_filter = in.get_enum<TextureFilter>(6, "a texture's minification filter");
  t->mag_filter = in.get_enum<TextureFilter>(6, "a texture's magnification filter");
  t->wrap_s = in.get_enum<TextureWrap>(5, "a texture's s wrap mode");
  t->wrap_t = in.get_enum<TextureWrap>(5, "a texture's t wrap mode");
  t->border_color = in.get<glm::vec4>("a texture's border colour");
  t->min_lod = in.get<float>("a texture's minimum level of detail");
  t->max_lod = in.get<float>("a texture's maximum level of detail");
  t->base_level = in.get<std::int32_t>("a texture's base level");
  t->max_level = in.get<std::int32_t>("a texture's maximum level");
  const std::size_t levels = in.get_count(kMinLevelSize, "a texture's level list");
  t->levels.resize(levels);
  for (TextureImage& level : t->levels) {
    level.width = in.get<std::int32_t>("a texture level's width");
    level.height = in.get<std::int32_t>("a texture level's height");
    if (level.width < 0 || level.height < 0) in.fail("a texture level has a negative size");
    level.texels = in.get_array<glm::u8vec4>("a texture level's texels");
    // TextureImage::at indexes width x height texels without checking.
    if (level.texels.size() !=
        static_cast<std::size_t>(level.width) * static_cast<std::size_t>(level.height)) {
      in.fail("a " + std::to_string(level.width) + " x " + std::to_string(level.height) +
              " texture level holds " + std::to_string(level.texels.size()) + " texels");
    }
  }
  return t;
}

void put_mesh(StreamWriter& out, const Mesh& mesh, std::uint32_t texture) {
  out.put_string(mesh.name);
  out.put_string(mesh.material_name);
  put_material(out, mesh.material);
  out.put_array(mesh.positions);
  out.put_array(mesh.normals);
  out.put_array(mesh.colors);
  out.put_array(mesh.texcoords);
  out.put_array(mesh.indices);
  out.put(texture);
}

// What every imported mesh satisfies (mesh.hpp), so that the renderer may rely on it whether
// the mesh came from this process or from a child.
void check_mesh(const StreamReader& in, const Mesh& mesh) {
  const std::size_t n = mesh.positions.size();
  if (mesh.normals.size() != n) in.fail("a mesh's normals are not one per position");
  if (!mesh.colors.empty() && mesh.colors.size() != n) {
    in.fail("a mesh's colours are not one per position");
  }
  if (!mesh.texcoords.empty() && mesh.texcoords.size() != n) {
    in.fail("a mesh's texture coordinates are not one per position");
  }
  if (mesh.indices.size() % 3 != 0) in.fail("a mesh's index count is not a multiple of 3");
  for (const std::uint32_t index : mesh.indices) {
    if (index >= n) in.fail("a mesh's index " + std::to_string(index) + " is out of range");
  }
}

// The smallest encoded mesh: two empty strings, the material, five empty arrays, the texture.
constexpr std::size_t kMinMeshSize = 2 * 8 + 4 * 16 + 4 + 5 * 8 + 4;
constexpr std::size_t kMinTextureSize = 5 + 16 + 4 + 4 + 4 + 4 + 8;

std::string model_payload(const Model& model) {
  StreamWriter out;
  out.put_string(model.source.string());
  out.put_count(model.warnings.size());
  for (const std::string& warning : model.warnings) out.put_string(warning);
  // Textures once each, in a table the meshes refer to, so that meshes sharing one texture
  // still share it after decoding.
  std::map<const Texture2D*, std::uint32_t> texture_ids;
  std::vector<const Texture2D*> textures;
  for (const Mesh& mesh : model.meshes) {
    if (mesh.texture && texture_ids.emplace(mesh.texture.get(), textures.size()).second) {
      textures.push_back(mesh.texture.get());
    }
  }
  out.put_count(textures.size());
  for (const Texture2D* texture : textures) put_texture(out, *texture);
  out.put_count(model.meshes.size());
  for (const Mesh& mesh : model.meshes) {
    put_mesh(out, mesh, mesh.texture ? texture_ids.at(mesh.texture.get()) : kNoTexture);
  }
  return out.take();
}

Model decode_model(StreamReader& in) {
  Model model;
  model.source = in.get_string("the model's source path");
  model.warnings.resize(in.get_count(8, "the warning list"));
  for (std::string& warning : model.warnings) warning = in.get_string("a warning");
  std::vector<std::shared_ptr<const Texture2D>> textures(
      in.get_count(kMinTextureSize, "the texture table"));
  for (auto& texture : textures) texture = get_texture(in);
  model.meshes.resize(in.get_count(kMinMeshSize, "the mesh list"));
  for (Mesh& mesh : model.meshes) {
    mesh.name = in.get_string("a mesh's name");
    mesh.material_name = in.get_string("a mesh's material name");
    mesh.material = get_material(in);
    mesh.positions = in.get_array<glm::vec3>("a mesh's positions");
    mesh.normals = in.get_array<glm::vec3>("a mesh's normals");
    mesh.colors = in.get_array<glm::vec4>("a mesh's colours");
    mesh.texcoords = in.get_array<glm::vec2>("a mesh's texture coordinates");
    mesh.indices = in.get_array<std::uint32_t>("a mesh's indices");
    const auto texture = in.get<std::uint32_t>("a mesh's texture");
    if (texture != kNoTexture) {
      if (texture >= textures.size()) in.fail("a mesh names texture " + std::to_string(texture));
      mesh.texture = textures[texture];
    }
    check_mesh(in, mesh);
  }
  return model;
}

std::string framed(AnswerKind kind, std::string_view payload) {
  StreamWriter out;
  for (const char c : kMagic) out.put(c);
  out.put(kModelStreamVersion);
  out.put(static_cast<std::uint8_t>(kind));
  out.put_count(payload.size());
  std::string bytes = out.take();
  bytes.append(payload);
  return bytes;
}

}  // namespace

std::string encode_model_answer(const Model& model) {
  return framed(AnswerKind::Model, model_payload(model));
}

std::string encode_error_answer(std::string_view message) {
  return framed(AnswerKind::Error, message);
}

std::string encode_out_of_memory_answer() {
  return framed(AnswerKind::OutOfMemory, {});
}

ImportAnswer decode_answer(std::string_view bytes) {
  if (bytes.size() < kHeaderSize) {
    throw Error("the stream is " + std::to_string(bytes.size()) + " bytes, shorter than its " +
                std::to_string(kHeaderSize) + "-byte header");
  }
  StreamReader in(bytes);
  for (const char c : kMagic) {
    if (in.get<char>("the magic") != c) in.fail("the stream does not start with SGLM");
  }
  if (const auto version = in.get<std::uint32_t>("the version"); version != kModelStreamVersion) {
    in.fail("format version " + std::to_string(version) + ", expected " +
            std::to_string(kModelStreamVersion));
  }
  ImportAnswer answer;
  answer.kind = in.get_enum<AnswerKind>(4, "the answer kind");
  if (static_cast<int>(answer.kind) == 0) in.fail("the answer kind is 0");
  const auto payload = in.get<std::uint64_t>("the payload length");
  if (payload != in.left()) {
    in.fail("the header announces " + std::to_string(payload) + " payload bytes but " +
            std::to_string(in.left()) + " follow");
  }
  switch (answer.kind) {
    case AnswerKind::Model:
      answer.model = decode_model(in);
      break;
    case AnswerKind::Error:
      answer.message = std::string(bytes.substr(in.position()));
      if (answer.message.empty()) in.fail("the error answer has no message");
      return answer;
    case AnswerKind::OutOfMemory:
      break;
  }
  if (in.left() != 0) in.fail(std::to_string(in.left()) + " bytes are left after the answer");
  return answer;
}

}  // namespace softgl::scene
