// Google Benchmark micro-benchmarks, one per pipeline stage (vertex, clip, setup, bin,
// raster, shade) and the whole draw, with triangles/s or pixels/s counters (docs/PERFORMANCE.md).
// These measure softgl alone; `make bench` compares whole frames with Mesa.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "bench_mesh.hpp"
#include "clip/clip.hpp"
#include "pipeline/tile_bins.hpp"
#include "raster/triangle_raster.hpp"
#include "raster/triangle_setup.hpp"
#include "softgl/draw.hpp"
#include "softgl/framebuffer.hpp"
#include "softgl/lighting.hpp"
#include "softgl/pipeline.hpp"
#include "vertex/vertex_processing.hpp"

namespace {

using namespace softgl;

constexpr int kWidth = 1920, kHeight = 1080;

// A lit sphere seen from the front, filling the frame, as in the whole-frame benchmark.
struct SphereScene {
  bench::BenchMesh mesh;
  DrawState state;
  VertexStream stream;

  explicit SphereScene(std::size_t triangles, ShadingModel shading = ShadingModel::Gouraud)
      : mesh(bench::make_sphere(triangles)) {
    const float aspect = float(kWidth) / float(kHeight);
    state.projection = glm::mat4(0.0f);
    const float t = std::tan(glm::radians(20.0f)), n = 1.0f, f = 5.0f;
    state.projection[0][0] = 1.0f / (t * aspect);
    state.projection[1][1] = 1.0f / t;
    state.projection[2][2] = -(f + n) / (f - n);
    state.projection[2][3] = -1.0f;
    state.projection[3][2] = -2.0f * f * n / (f - n);
    state.modelview = glm::mat4(1.0f);
    state.modelview[3] = glm::vec4(0.0f, 0.0f, -1.0f / t, 1.0f);
    state.viewport = {0, 0, kWidth, kHeight};
    state.depth_test = true;
    state.cull = CullMode::Back;
    state.lighting = true;
    state.shading = shading;
    Light light;
    light.position = glm::vec4(-1.0f, 1.0f, 0.5f, 1.0f);
    light.enabled = true;
    state.light.lights[0] = light;
    stream.positions = {&mesh.positions[0].x, 3, 0, mesh.positions.size()};
    stream.normals = {&mesh.normals[0].x, 3, 0, mesh.normals.size()};
    stream.indices = mesh.indices;
  }
  DrawCall call() const { return {PrimitiveType::Triangles, stream, &state}; }
};

void BM_VertexProcessing(benchmark::State& s) {
  SphereScene scene(static_cast<std::size_t>(s.range(0)));
  std::vector<ClipVertex> out;
  for (auto _ : s) {
    vertex::process_vertices(scene.state, scene.stream, scene.mesh.positions.size(), out);
    benchmark::DoNotOptimize(out.data());
  }
  s.counters["vertices/s"] = benchmark::Counter(
      double(scene.mesh.positions.size()) * double(s.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VertexProcessing)->Arg(6'240)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

void BM_ClipTriangleAcrossTwoPlanes(benchmark::State& s) {
  std::vector<ClipVertex> triangle(3), out;
  triangle[0].clip = {-2.0f, -0.5f, 0.0f, 1.0f};
  triangle[1].clip = {0.5f, -0.5f, 0.0f, 1.0f};
  triangle[2].clip = {0.5f, 2.0f, 0.0f, 1.0f};
  const clip::ClipPlanes planes;
  for (auto _ : s) {
    benchmark::DoNotOptimize(clip::clip_polygon_homogeneous(triangle, planes, out));
  }
  s.counters["triangles/s"] =
      benchmark::Counter(double(s.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClipTriangleAcrossTwoPlanes);

WindowVertex window_vertex(float x, float y) {
  WindowVertex v;
  v.xy = {x, y};
  v.z = 0.5f;
  return v;
}

void BM_TriangleSetup(benchmark::State& s) {
  const PixelRect rect{0, 0, kWidth, kHeight};
  const WindowVertex a = window_vertex(10.3f, 10.7f), b = window_vertex(30.1f, 12.2f),
                     c = window_vertex(15.5f, 28.9f);
  raster::TriangleSetup setup;
  for (auto _ : s) benchmark::DoNotOptimize(raster::setup_triangle(a, b, c, rect, setup));
  s.counters["triangles/s"] =
      benchmark::Counter(double(s.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TriangleSetup);

// Binning alone: the tiles of 1M triangles' candidate pixels (boxes of 1 to range(0) pixels
// a side anywhere in the frame) and an entry in each of their bins, in the chunks a tiled
// draw's first pass fills (tile_bins.hpp), on one thread.
void BM_BinTriangles(benchmark::State& s) {
  std::mt19937 rng(7);
  const int side = static_cast<int>(s.range(0));
  std::vector<PixelRect> boxes(1'000'000);
  for (PixelRect& b : boxes) {
    const int x = static_cast<int>(rng() % (kWidth - side)),
              y = static_cast<int>(rng() % (kHeight - side));
    b = {x, y, x + 1 + static_cast<int>(rng() % side), y + 1 + static_cast<int>(rng() % side)};
  }
  const pipeline::TileGrid grid = pipeline::TileGrid::over({0, 0, kWidth, kHeight});
  const std::size_t chunks =
      (boxes.size() + pipeline::kChunkPrimitives - 1) / pipeline::kChunkPrimitives;
  pipeline::TileBins bins;
  for (auto _ : s) {
    bins.reset(grid, chunks);
    for (std::size_t chunk = 0; chunk < chunks; ++chunk) bins.clear_chunk(chunk, false);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      bins.add(i / pipeline::kChunkPrimitives, pipeline::tiles_of_bounds(grid, boxes[i]),
               static_cast<std::uint32_t>(i));
    }
    benchmark::DoNotOptimize(bins.bin(0, 0).data());
  }
  s.counters["triangles/s"] = benchmark::Counter(double(boxes.size()) * double(s.iterations()),
                                                 benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BinTriangles)->Arg(4)->Arg(64)->Unit(benchmark::kMillisecond);

// Coverage only: the half-space traversal of one triangle of about `range(0)` pixels.
void BM_RasterCoverage(benchmark::State& s) {
  const float side = std::sqrt(2.0f * float(s.range(0)));
  const PixelRect rect{0, 0, kWidth, kHeight};
  raster::TriangleSetup setup;
  const WindowVertex a = window_vertex(100.25f, 100.5f);
  const WindowVertex b = window_vertex(100.25f + side, 100.5f);
  const WindowVertex c = window_vertex(100.25f, 100.5f + side);
  raster::setup_triangle(a, b, c, rect, setup);
  std::int64_t covered = 0;
  for (auto _ : s) {
    raster::for_each_covered_pixel(setup, rect,
                                   [&](int, int, const raster::EdgeValues&) { ++covered; });
    benchmark::DoNotOptimize(covered);
  }
  s.counters["pixels/s"] = benchmark::Counter(double(covered), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RasterCoverage)->Arg(1)->Arg(64)->Arg(4096)->Arg(262144);

// The lighting equation alone, once per call: what Gouraud pays per vertex and Phong per pixel.
void BM_ShadeLighting(benchmark::State& s) {
  LightingState light;
  light.lights[0].enabled = true;
  light.lights[0].position = glm::vec4(-1.0f, 1.0f, 0.5f, 1.0f);
  SurfacePoint p{{0.1f, 0.2f, -2.0f}, glm::normalize(glm::vec3(0.2f, 0.3f, 1.0f)), glm::vec4(1.0f)};
  for (auto _ : s) {
    benchmark::DoNotOptimize(evaluate_lighting(light, light.front, p));
    p.position.x += 1e-6f;
  }
  s.counters["evaluations/s"] =
      benchmark::Counter(double(s.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ShadeLighting);

// One whole draw of the sphere into a 1920x1080 frame, cleared each time.
void BM_DrawSphere(benchmark::State& s) {
  const auto shading = static_cast<ShadingModel>(s.range(1));
  SphereScene scene(static_cast<std::size_t>(s.range(0)), shading);
  Framebuffer fb(kWidth, kHeight);
  DrawStats stats;
  for (auto _ : s) {
    fb.clear_color(glm::vec4(0.0f));
    fb.clear_depth(1.0f);
    draw(scene.call(), fb, &stats);
  }
  s.counters["triangles/s"] = benchmark::Counter(
      double(scene.mesh.indices.size() / 3) * double(s.iterations()), benchmark::Counter::kIsRate);
  s.counters["fragments/s"] = benchmark::Counter(
      double(stats.fragments_generated) * double(s.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DrawSphere)
    ->ArgsProduct({{6'240, 1'000'000},
                   {int(ShadingModel::Flat), int(ShadingModel::Gouraud), int(ShadingModel::Phong)}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
