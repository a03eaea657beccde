#pragma once
// The code the libFuzzer targets run on each input, shared with the GoogleTest regression
// tests (tests/pipeline/fuzz_regression_test.cpp in process, and
// tests/scene/isolated_fuzz_replay_test.cpp isolated) so that an input saved in
// tests/regressions/<target>/ replays exactly what the fuzzer ran.
//
// Neither entry catches anything but softgl::Error: any other exception, a crash or a
// sanitizer report is a finding.
#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "softgl/draw.hpp"
#include "softgl/error.hpp"
#include "softgl/framebuffer.hpp"
#include "softgl/mesh.hpp"
#include "softgl/pipeline.hpp"
#include "softgl/render.hpp"
#include "softgl/scene.hpp"

namespace softgl::fuzz {

// ---------------------------------------------------------------------------------------------
// fuzz_model_import: byte 0 picks the extension (Assimp chooses its reader by extension first,
// so each format's parser sees every input), the rest is the file.

inline constexpr std::array<const char*, 7> kModelExtensions = {".obj", ".stl", ".ply", ".gltf",
                                                                ".glb", ".3ds", ".off"};

enum class ImportOutcome { Rejected, Rendered };

// Where Assimp runs: in this process (a crash inside Assimp is a crash of the caller, and
// libFuzzer sees the coverage of softgl's conversion code), or in a child process as the
// `softgl` commands run it (ImportOptions::isolate: a crash of Assimp is an Error; libFuzzer
// sees only the parent's code, the pre-screen and the render).
enum class ImportMode { InProcess, Isolated };

// With ImportMode::Isolated, below libFuzzer's -timeout (10 s in `make fuzz`), so that a hang
// inside Assimp is an answer rather than a finding.
inline constexpr double kIsolatedImportTimeLimitSeconds = 5.0;

struct ImportResult {
  ImportOutcome outcome = ImportOutcome::Rejected;
  std::string message;  // the softgl::Error's message when rejected
  // Isolated only: the child importer crashed, failed, timed out or answered garbage (the
  // messages of src/scene/isolated_import.cpp, which all start "cannot load model '<path>':
  // the importer "; messages that merely quote such words from the file do not count).
  bool importer_died = false;
};

// One folder per process: libFuzzer's -fork/-jobs workers and parallel CTest runs must not
// overwrite each other's input file.
inline std::filesystem::path scratch_dir() {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("softgl-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline ImportResult run_model_import(const std::uint8_t* data, std::size_t size,
                                     ImportMode mode = ImportMode::InProcess) {
  ImportResult result;
  if (size == 0) return result;
  const char* extension = kModelExtensions[data[0] % kModelExtensions.size()];
  const std::filesystem::path path = scratch_dir() / (std::string("input") + extension);
  {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    Scene scene;
    ImportOptions import;
    import.isolate = mode == ImportMode::Isolated;
    import.time_limit_seconds = import.isolate ? kIsolatedImportTimeLimitSeconds : 0.0;
    scene.model = load_model(path, import);
    RenderOptions options;
    options.width = 32;
    options.height = 24;
    // The higher bits of byte 0 vary what the render exercises of the loaded meshes.
    options.shading = static_cast<ShadingModel>((data[0] / kModelExtensions.size()) % 3);
    options.raster = (data[0] & 0x80) ? RasterMethod::Scanline : RasterMethod::HalfSpace;
    render_scene(scene, options);
    result.outcome = ImportOutcome::Rendered;
  } catch (const Error& error) {
    result.message = error.what();
    const std::string died = "cannot load model '" + path.string() + "': the importer ";
    result.importer_died =
        mode == ImportMode::Isolated && result.message.compare(0, died.size(), died) == 0;
  }
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
  std::filesystem::remove(path.parent_path(), ignored);  // leave nothing behind in /tmp
  return result;
}

// ---------------------------------------------------------------------------------------------
// fuzz_pipeline: the bytes are read front to back as a DrawState and a vertex stream; reading
// past the end gives zeros, so every input, however short, is one draw.

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(byte() | (byte() << 8)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(u16()) | (std::uint32_t{u16()} << 16); }
  // Any float bit pattern: NaN, infinities, denormals, 3.4e38 all reach the pipeline.
  float raw_float() {
    const std::uint32_t bits = u32();
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
  }
  bool remaining() const { return pos_ < size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

inline constexpr int kPipelineWidth = 32;
inline constexpr int kPipelineHeight = 24;
inline constexpr std::size_t kMaxPipelineVertices = 256;

// A matrix as the bytes choose it: identity, a scale-and-translate (the common modelview), a
// perspective-like matrix from four floats (w != 1 reaches clipping) or sixteen raw floats.
inline glm::mat4 read_matrix(ByteReader& in) {
  glm::mat4 m(1.0f);
  switch (in.byte() % 4) {
    case 0:
      break;
    case 1:
      for (int i = 0; i < 3; ++i) m[i][i] = in.raw_float();
      for (int i = 0; i < 3; ++i) m[3][i] = in.raw_float();
      break;
    case 2:
      m[0][0] = in.raw_float();
      m[1][1] = in.raw_float();
      m[2][2] = in.raw_float();
      m[3][2] = in.raw_float();
      m[2][3] = -1.0f;
      m[3][3] = 0.0f;
      break;
    default:
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = in.raw_float();
      break;
  }
  return m;
}

struct PipelineInput {
  PrimitiveType primitive = PrimitiveType::Triangles;
  DrawState state;
  int position_size = 4;
  std::vector<float> positions;
  std::vector<float> colors;   // 4 per vertex, or empty
  std::vector<float> normals;  // 3 per vertex, or empty
  std::vector<std::uint32_t> indices;
  std::size_t vertex_count = 0;
};

inline PipelineInput decode_pipeline_input(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  PipelineInput input;
  DrawState& s = input.state;
  input.primitive = static_cast<PrimitiveType>(in.byte() % 10);

  const std::uint8_t modes = in.byte();
  s.cull = static_cast<CullMode>(modes % 4);
  s.front_face = (modes & 0x04) ? FrontFace::CW : FrontFace::CCW;
  s.shading = static_cast<ShadingModel>(((modes >> 3) & 3) % 3);
  s.lighting = (modes & 0x20) != 0;
  s.normalize = (modes & 0x40) != 0;
  s.light.two_sided = (modes & 0x80) != 0;

  const std::uint8_t depth = in.byte();
  s.depth_test = (depth & 0x01) != 0;
  s.depth_write = (depth & 0x02) != 0;
  s.depth_func = static_cast<DepthFunc>((depth >> 2) % 8);
  if (depth & 0x40) {
    s.depth_range_near = in.raw_float();
    s.depth_range_far = in.raw_float();
  }

  // The viewport within what validate() accepts: mostly around the small target; with the top
  // bit, anywhere in the supported range (16384 wide, origin within +-32768), which pushes
  // window coordinates to the edge of the rasterizer's fixed-point range.
  const std::uint8_t vp = in.byte();
  if (vp & 0x80) {
    s.viewport.width = 1 + in.u16() % Framebuffer::kMaxDimension;
    s.viewport.height = 1 + in.u16() % Framebuffer::kMaxDimension;
    s.viewport.x = static_cast<int>(in.u16() % 65537) - 32768;
    s.viewport.y = static_cast<int>(in.u16() % 65537) - 32768;
  } else if (vp & 0x40) {
    s.viewport.width = 1 + in.byte() % 96;
    s.viewport.height = 1 + in.byte() % 96;
    s.viewport.x = static_cast<int>(in.byte() % 97) - 48;
    s.viewport.y = static_cast<int>(in.byte() % 97) - 48;
  } else {
    s.viewport = {0, 0, kPipelineWidth, kPipelineHeight};
  }
  if (vp & 0x20) {
    const int x0 = in.byte() % 40 - 4;
    const int y0 = in.byte() % 30 - 3;
    s.scissor = PixelRect{x0, y0, x0 + in.byte() % 40, y0 + in.byte() % 30};
  }
  s.color_mask = glm::bvec4((vp & 1) == 0, (vp & 2) == 0, (vp & 4) == 0, (vp & 8) == 0);
  s.point_size = (vp & 0x10) ? in.raw_float() : 1.0f + static_cast<float>(in.byte() % 8);

  s.modelview = read_matrix(in);
  s.projection = read_matrix(in);

  if (s.lighting) {
    Light& light = s.light.lights[0];
    light.enabled = true;
    light.position = {in.raw_float(), in.raw_float(), in.raw_float(), in.raw_float()};
    const std::uint8_t light_bits = in.byte();
    if (light_bits & 1) {
      light.spot_cutoff_degrees = static_cast<float>(in.byte() % 91);
      light.spot_exponent = static_cast<float>(in.byte() % 129);
    }
    if (light_bits & 2) {
      light.constant_attenuation = in.raw_float();
      light.linear_attenuation = in.raw_float();
      light.quadratic_attenuation = in.raw_float();
    }
    s.light.front.specular = glm::vec4(0.5f);
    s.light.front.shininess = static_cast<float>(in.byte() % 129);
    s.light.specular_model = (light_bits & 4) ? SpecularModel::Phong : SpecularModel::BlinnPhong;
  }

  // The vertex stream: attribute presence, then the vertices, then the indices.
  const std::uint8_t stream = in.byte();
  input.position_size = 2 + stream % 3;
  const bool has_colors = (stream & 0x04) != 0;
  const bool has_normals = (stream & 0x08) != 0;
  const std::size_t count = in.byte() % (kMaxPipelineVertices + 1);
  for (std::size_t v = 0; v < count; ++v) {
    for (int c = 0; c < input.position_size; ++c) input.positions.push_back(in.raw_float());
    if (has_colors)
      for (int c = 0; c < 4; ++c) input.colors.push_back(in.raw_float());
    if (has_normals)
      for (int c = 0; c < 3; ++c) input.normals.push_back(in.raw_float());
  }
  input.vertex_count = count;
  // With indices: mostly small ones (some one past the end, which must throw), and with the
  // top bit raw 32-bit values, up to 0xffffffff.
  if (stream & 0x10) {
    const std::size_t index_count = in.byte() % (3 * kMaxPipelineVertices + 1);
    for (std::size_t i = 0; i < index_count && in.remaining(); ++i) {
      input.indices.push_back((stream & 0x80) ? in.u32()
                                              : static_cast<std::uint32_t>(in.byte()) %
                                                    static_cast<std::uint32_t>(count + 1));
    }
  }
  // Without the flag, vertex_count may ask for more vertices than there are (an error).
  if (stream & 0x20) input.vertex_count = count + in.byte() % 4;
  return input;
}

struct DrawResult {
  bool drawn = false;  // false: softgl::Error
  std::string message;
  std::vector<std::uint32_t> color;  // the colour buffer after the draw
};

inline DrawResult draw_pipeline_input(const PipelineInput& input, RasterMethod raster) {
  DrawState state = input.state;
  state.raster = raster;
  DrawCall call;
  call.primitive = input.primitive;
  call.state = &state;
  VertexStream& v = call.vertices;
  const std::size_t n = input.positions.size() / static_cast<std::size_t>(input.position_size);
  if (n > 0) v.positions = {input.positions.data(), input.position_size, 0, n};
  if (!input.colors.empty()) v.colors = {input.colors.data(), 4, 0, input.colors.size() / 4};
  if (!input.normals.empty()) v.normals = {input.normals.data(), 3, 0, input.normals.size() / 3};
  v.indices = input.indices;
  v.vertex_count = input.vertex_count;
  v.current_color = glm::vec4(0.9f, 0.5f, 0.2f, 1.0f);

  Framebuffer fb(kPipelineWidth, kPipelineHeight);
  fb.clear_color({0.0f, 0.0f, 0.0f, 0.0f});
  fb.clear_depth(1.0f);
  DrawResult result;
  try {
    draw(call, fb);
    result.drawn = true;
  } catch (const Error& error) {
    result.message = error.what();
  }
  const std::uint32_t* pixels = fb.color_data();
  result.color.assign(pixels, pixels + static_cast<std::size_t>(kPipelineWidth) * kPipelineHeight);
  return result;
}

struct PipelineResult {
  DrawResult half_space;
  DrawResult scanline;
  // The two rasterizers must agree byte for byte (docs/ARCHITECTURE.md); the pixel where they
  // first differ, when they do.
  std::optional<std::size_t> first_mismatch;
  bool errors_differ = false;
};

inline PipelineResult run_pipeline(const std::uint8_t* data, std::size_t size) {
  const PipelineInput input = decode_pipeline_input(data, size);
  PipelineResult r;
  r.half_space = draw_pipeline_input(input, RasterMethod::HalfSpace);
  r.scanline = draw_pipeline_input(input, RasterMethod::Scanline);
  r.errors_differ = r.half_space.drawn != r.scanline.drawn;
  for (std::size_t i = 0; i < r.half_space.color.size(); ++i) {
    if (r.half_space.color[i] != r.scanline.color[i]) {
      r.first_mismatch = i;
      break;
    }
  }
  return r;
}

}  // namespace softgl::fuzz
