// `make bench`: the whole-frame comparison of docs/PERFORMANCE.md. Runs the same GL program
// (bench/gl/frame_bench.c) built against Mesa's libOSMesa (llvmpipe, its allocator tuned as the
// speed issue describes) and against libsoftgl_osmesa, interleaved round by round, and prints
// the medians, their ratio and how well the two last frames agree, and softgl on one thread
// in the same rounds (its speed-up to the run's thread count; its picture checked to be the
// same bytes); then the speed issue's targets, met or not by this run.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "bench_mesh.hpp"
#include "output/image_compare.hpp"
#include "softgl/error.hpp"

namespace {

namespace fs = std::filesystem;
using softgl::bench::BenchMesh;

struct Scene {
  std::string name;
  std::string what;
  // Makes the mesh (called only when its file is not there yet).
  BenchMesh (*make)(const fs::path& models);
};

fs::path bunny_path() {
  return "/usr/share/glmark2/models/bunny.obj";
}

const Scene kScenes[] = {
    {"bunny", "Stanford bunny (glmark2-data), 69,666 triangles",
     [](const fs::path&) { return softgl::bench::from_model(bunny_path()); }},
    {"dragon", "Stanford dragon scan (../shared/models), 871,414 triangles",
     [](const fs::path& models) {
       // Assimp does not read .gz: decompress beside the other scenes first.
       const fs::path ply = fs::path(SOFTGL_BENCH_SCENES_DIR) / "dragon_vrip.ply";
       if (!fs::exists(ply)) {
         const std::string command =
             "gzip -dc '" + (models / "dragon_vrip.ply.gz").string() + "' > '" + ply.string() + "'";
         if (std::system(command.c_str()) != 0) throw softgl::Error("cannot decompress the dragon");
       }
       return softgl::bench::from_model(ply);
     }},
    {"sphere_1m", "sphere, 1M triangles filling the frame",
     [](const fs::path&) { return softgl::bench::make_sphere(1'000'000); }},
    {"sphere_6k", "sphere, 6,240 triangles filling the frame (fill-bound)",
     [](const fs::path&) { return softgl::bench::make_sphere(6'240); }},
    {"layers", "16 frame-sized lit layers drawn back to front (fill-bound)",
     [](const fs::path&) { return softgl::bench::make_layers(16); }},
    {"tiny_1m", "1M separate triangles of about one pixel (geometry-bound)",
     [](const fs::path&) { return softgl::bench::make_tiny_triangles(1'000'000, 2.0f / 1080.0f); }},
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}

// One frame_bench run: its median and fastest frame, in ms (NaN on failure).
struct FrameTimes {
  double median = NAN, fastest = NAN;
};

FrameTimes run(const std::string& environment, const fs::path& program, const fs::path& mesh,
               const std::string& mode, int width, int height, int frames,
               const fs::path& picture) {
  std::ostringstream command;
  command << environment << ' ' << program << ' ' << mesh << ' ' << mode << ' ' << width << ' '
          << height << ' ' << frames << ' ' << picture;
  FILE* pipe = popen(command.str().c_str(), "r");
  if (pipe == nullptr) return {};
  FrameTimes t;
  if (std::fscanf(pipe, "%lf %lf", &t.median, &t.fastest) != 2) t = {};
  if (pclose(pipe) != 0) return {};
  return t;
}

// Whether two files hold the same bytes (false where either cannot be read).
bool same_bytes(const fs::path& a, const fs::path& b) {
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  if (!fa || !fb) return false;
  return std::equal(std::istreambuf_iterator<char>(fa), std::istreambuf_iterator<char>(),
                    std::istreambuf_iterator<char>(fb), std::istreambuf_iterator<char>());
}

// One row of the table, what the targets read.
struct CaseResult {
  std::string scene, mode;
  double ratio = NAN;      // the median of the rounds' own ratios
  double softgl_ms = NAN;  // softgl's median of the rounds' medians
  // softgl on one thread against the run's thread count: the median of the rounds' ratios of
  // their medians (NaN where the run did not time one thread).
  double scaling = NAN;
  // TinyGL's median frame against softgl's, on the run's threads and on one thread: medians
  // of the rounds' ratios (NaN where the run was given no TinyGL program, or timed no single
  // thread).
  double tinygl_ratio = NAN, tinygl_one_thread_ratio = NAN;
};

// The speed issue's targets (docs/PERFORMANCE.md), each met or not by this run's rows: the
// speed-ups by the median of the rounds' ratios, the times by softgl's median frame. A target
// whose rows the run did not make (--scenes, --modes) is named as not measured, as is the
// one from one thread to two where the run timed no single thread, and the TinyGL one where
// the run was given no TinyGL program (--tinygl).
void print_targets(const std::vector<CaseResult>& rows, int threads, int width, int height) {
  std::printf(
      "\nTargets (the speed issue's, for 1920x1080 on two threads; this run: %dx%d, %d "
      "thread%s):\n",
      width, height, threads, threads == 1 ? "" : "s");
  const auto find = [&](const std::string& scene, const std::string& mode) -> const CaseResult* {
    for (const CaseResult& r : rows) {
      if (r.scene == scene && r.mode == mode) return &r;
    }
    return nullptr;
  };
  // Each mode's `ratio` at least least_ratio (and softgl's median frame in ms_mode at most
  // most_ms), the ratio `beside` (if any) shown after it, unjudged; not measured where a row
  // or its ratio is missing.
  const auto check = [&](const std::string& what, const std::string& scene,
                         const std::vector<std::string>& modes, double least_ratio, double most_ms,
                         const std::string& ms_mode, double CaseResult::*ratio = &CaseResult::ratio,
                         double CaseResult::*beside = nullptr, const char* beside_name = "") {
    std::string measured;
    bool met = true, complete = true;
    for (const std::string& mode : modes) {
      const CaseResult* r = find(scene, mode);
      if (r == nullptr || std::isnan(r->*ratio)) {
        complete = false;
        continue;
      }
      char part[128];
      std::snprintf(part, sizeof part, "%s%s %.2fx", measured.empty() ? "" : ", ", mode.c_str(),
                    r->*ratio);
      measured += part;
      met = met && r->*ratio >= least_ratio;
      if (beside != nullptr && !std::isnan(r->*beside)) {
        std::snprintf(part, sizeof part, " (%s %.2fx)", beside_name, r->*beside);
        measured += part;
      }
      if (mode == ms_mode) {
        std::snprintf(part, sizeof part, " (%.2f ms)", r->softgl_ms);
        measured += part;
        met = met && r->softgl_ms <= most_ms;
      }
    }
    std::printf("- %s: %s%s\n", what.c_str(),
                !complete ? "not measured" : (met ? "met" : "NOT met"),
                measured.empty() ? "" : (" — " + measured).c_str());
  };
  const std::vector<std::string> all{"flat", "gouraud", "phong"};
  check("bunny: Gouraud and Phong at least 5x, Phong at most 3.4 ms", "bunny", {"gouraud", "phong"},
        5.0, 3.4, "phong");
  check("1M-triangle sphere: at least 3x", "sphere_1m", all, 3.0, INFINITY, "");
  // 21 M triangles/s: a frame of its 1M triangles in at most 1e6 / 21e6 s.
  check("1M tiny triangles: at least 5x and 21 M triangles/s (Gouraud at most 47.62 ms)", "tiny_1m",
        all, 5.0, 1000.0 / 21.0, "gouraud");
  check("fill-bound sphere: at least 3x, Phong at most 5 ms", "sphere_6k", all, 3.0, 5.0, "phong");
  // Every row's scaling, the least of them named: the target holds for every scene and mode.
  const CaseResult* least = nullptr;
  bool every_row_scaled = !rows.empty() && threads == 2;
  for (const CaseResult& r : rows) {
    if (std::isnan(r.scaling)) {
      every_row_scaled = false;
    } else if (least == nullptr || r.scaling < least->scaling) {
      least = &r;
    }
  }
  const bool all_scenes = rows.size() == std::size(kScenes) * 3;
  if (!every_row_scaled || least == nullptr) {
    std::printf("- one thread to two at least 1.7x on every scene: not measured%s\n",
                threads == 2 ? "" : " (the run is not on two threads)");
  } else {
    std::printf("- one thread to two at least 1.7x on every scene: %s — least %s %s %.2fx\n",
                !all_scenes ? "not measured (not every scene and mode)"
                            : (least->scaling >= 1.7 ? "met" : "NOT met"),
                least->scene.c_str(), least->mode.c_str(), least->scaling);
  }
  // Faster than TinyGL on the bunny in every mode: judged on the run's threads (a ratio above
  // 1), the one-thread ratios shown beside them (TinyGL draws on one thread).
  check("bunny faster than TinyGL in every mode", "bunny", all, std::nextafter(1.0, 2.0), INFINITY,
        "", &CaseResult::tinygl_ratio, &CaseResult::tinygl_one_thread_ratio, "one thread");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"softgl vs Mesa llvmpipe, whole frames of the same GL program"};
  int threads = 2, rounds = 3, frames = 5;
  std::string size = "1920x1080";
  std::vector<std::string> scenes, modes{"flat", "gouraud", "phong"};
  fs::path models = SOFTGL_SHARED_MODELS_DIR;
  app.add_option("--threads", threads,
                 "Threads for both renderers (LP_NUM_THREADS, SOFTGL_THREADS)")
      ->check(CLI::Range(1, 64));
  app.add_option("--rounds", rounds, "Interleaved runs of each program per case")
      ->check(CLI::Range(1, 100));
  app.add_option("--frames", frames, "Timed frames per run (after 2 warm-up frames)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--size", size, "Frame size WxH");
  app.add_option("--scenes", scenes, "Scenes (default: all)");
  app.add_option("--modes", modes, "flat, gouraud, phong");
  app.add_option("--models", models, "The shared models folder (the dragon)");
  bool scaling = true;
  app.add_flag("--scaling,!--no-scaling", scaling,
               "Also time softgl on one thread in each round, for the one-to-two-threads target "
               "(default on)");
  fs::path tinygl;
  app.add_option("--tinygl", tinygl,
                 "A frame_bench built against TinyGL (the same arguments and output), timed in "
                 "the same rounds")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  int width = 0, height = 0;
  if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2 || width <= 0 || height <= 0) {
    std::cerr << "bench: --size must be WxH\n";
    return 1;
  }

  const fs::path bin = SOFTGL_BENCH_PROGRAMS_DIR;
  const fs::path out = SOFTGL_BENCH_SCENES_DIR;
  fs::create_directories(out);
  const std::string mesa_env =
      "GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=" + std::to_string(threads) +
      " GLIBC_TUNABLES=glibc.malloc.trim_threshold=1073741824:glibc.malloc.mmap_threshold="
      "268435456";
  const std::string softgl_env = "SOFTGL_THREADS=" + std::to_string(threads);
  // softgl on one thread, in the same rounds: its speed-up from one thread to `threads`.
  const bool time_one_thread = scaling && threads > 1;

  // Medians of the rounds' medians, and the fastest frame of all rounds (the frame the
  // machine's other load disturbed least), each with its ratio; and the median of the rounds'
  // own ratios: the two runs of a round follow each other, so a change in the machine's
  // other load that lasts longer than a round moves both of them, not their ratio.
  std::printf(
      "| scene | shading | llvmpipe ms | softgl ms | softgl speed-up | llvmpipe fastest | "
      "softgl fastest | speed-up (fastest) | speed-up (median of rounds) | "
      "pixels within 2/255 |%s%s\n",
      time_one_thread ? " softgl 1 thread ms | 1 thread to the run's (median of rounds) |" : "",
      tinygl.empty() ? ""
                     : (time_one_thread ? " TinyGL ms | vs TinyGL (median of rounds) | 1 thread "
                                          "vs TinyGL (median of rounds) |"
                                        : " TinyGL ms | vs TinyGL (median of rounds) |"));
  std::printf("|---|---|---|---|---|---|---|---|---|---|%s%s\n", time_one_thread ? "---|---|" : "",
              tinygl.empty() ? "" : (time_one_thread ? "---|---|---|" : "---|---|"));
  int failures = 0;
  std::vector<CaseResult> results;
  for (const Scene& scene : kScenes) {
    if (!scenes.empty() && std::find(scenes.begin(), scenes.end(), scene.name) == scenes.end())
      continue;
    const fs::path mesh = out / (scene.name + ".sgmesh");
    try {
      if (!fs::exists(mesh)) softgl::bench::write_bench_mesh(scene.make(models), mesh);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench: %s: %s\n", scene.name.c_str(), e.what());
      ++failures;
      continue;
    }
    for (const std::string& mode : modes) {
      std::vector<double> mesa_ms, softgl_ms, round_ratios, one_thread_ms, scaling_ratios;
      std::vector<double> tinygl_ms, tinygl_ratios, tinygl_one_thread_ratios;
      double mesa_fastest = INFINITY, softgl_fastest = INFINITY;
      const fs::path mesa_pic = out / (scene.name + "." + mode + ".mesa.img");
      const fs::path soft_pic = out / (scene.name + "." + mode + ".softgl.img");
      const fs::path one_thread_pic = out / (scene.name + "." + mode + ".softgl-1-thread.img");
      for (int r = 0; r < rounds; ++r) {
        const FrameTimes mesa = run(mesa_env, bin / "mesa" / "frame_bench", mesh, mode, width,
                                    height, frames, mesa_pic);
        const FrameTimes soft = run(softgl_env, bin / "softgl" / "frame_bench", mesh, mode, width,
                                    height, frames, soft_pic);
        if (time_one_thread) {
          const FrameTimes one = run("SOFTGL_THREADS=1", bin / "softgl" / "frame_bench", mesh, mode,
                                     width, height, frames, one_thread_pic);
          one_thread_ms.push_back(one.median);
          scaling_ratios.push_back(one.median / soft.median);
        }
        if (!tinygl.empty()) {  // its own picture, not compared: TinyGL has no subpixels
          const FrameTimes tiny = run("", tinygl, mesh, mode, width, height, frames, "/dev/null");
          tinygl_ms.push_back(tiny.median);
          tinygl_ratios.push_back(tiny.median / soft.median);
          if (time_one_thread) {
            tinygl_one_thread_ratios.push_back(tiny.median / one_thread_ms.back());
          }
        }
        mesa_ms.push_back(mesa.median);
        softgl_ms.push_back(soft.median);
        round_ratios.push_back(mesa.median / soft.median);
        mesa_fastest = std::fmin(mesa_fastest, mesa.fastest);  // fmin: NaN only if all are
        softgl_fastest = std::fmin(softgl_fastest, soft.fastest);
      }
      const double m = median(mesa_ms), s = median(softgl_ms);
      const auto a = softgl::output::read_raw_picture(mesa_pic);
      const auto b = softgl::output::read_raw_picture(soft_pic);
      double within = NAN;
      if (a && b && a->width == b->width && a->height == b->height)
        within = softgl::output::compare_pictures(*a, *b).within_2;
      const bool failed =
          std::any_of(mesa_ms.begin(), mesa_ms.end(), [](double v) { return std::isnan(v); }) ||
          std::any_of(softgl_ms.begin(), softgl_ms.end(), [](double v) { return std::isnan(v); }) ||
          std::any_of(one_thread_ms.begin(), one_thread_ms.end(),
                      [](double v) { return std::isnan(v); }) ||
          std::any_of(tinygl_ms.begin(), tinygl_ms.end(), [](double v) { return std::isnan(v); });
      // softgl's picture is the same bytes whatever the thread count (docs/ARCHITECTURE.md
      // "Threads"): a run that finds otherwise fails.
      if (time_one_thread && !failed && !same_bytes(soft_pic, one_thread_pic)) {
        std::fprintf(stderr, "bench: %s %s: softgl's pictures on 1 and %d threads differ\n",
                     scene.name.c_str(), mode.c_str(), threads);
        ++failures;
      }
      if (failed) ++failures;
      std::printf("| %s | %s | %.2f | %.2f | %.2fx | %.2f | %.2f | %.2fx | %.2fx | %.2f%% |",
                  scene.name.c_str(), mode.c_str(), m, s, m / s, mesa_fastest, softgl_fastest,
                  mesa_fastest / softgl_fastest, median(round_ratios), 100.0 * within);
      const double scaled = time_one_thread ? median(scaling_ratios) : NAN;
      if (time_one_thread) std::printf(" %.2f | %.2fx |", median(one_thread_ms), scaled);
      const double versus_tinygl = tinygl.empty() ? NAN : median(tinygl_ratios);
      const double one_thread_versus_tinygl =
          tinygl.empty() || !time_one_thread ? NAN : median(tinygl_one_thread_ratios);
      if (!tinygl.empty()) std::printf(" %.2f | %.2fx |", median(tinygl_ms), versus_tinygl);
      if (!tinygl.empty() && time_one_thread) std::printf(" %.2fx |", one_thread_versus_tinygl);
      std::printf("\n");
      std::fflush(stdout);
      if (!failed) {
        results.push_back({scene.name, mode, median(round_ratios), s, scaled, versus_tinygl,
                           one_thread_versus_tinygl});
      }
    }
  }
  print_targets(results, threads, width, height);
  return failures == 0 ? 0 : 1;
}
