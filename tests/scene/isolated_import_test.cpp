// ImportOptions::isolate (src/scene/isolated_import.cpp): the child process gives exactly the
// Model that an import in this process gives, or the same error; a child that crashes, hangs
// or answers garbage gives one softgl::Error naming what happened, and leaves no process and
// no file descriptor behind.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "scene/isolated_import.hpp"
#include "softgl/error.hpp"
#include "softgl/mesh.hpp"
#include "support/test_data.hpp"

namespace softgl {
namespace {

namespace fs = std::filesystem;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

ImportOptions isolated(double time_limit_seconds = 0.0) {
  ImportOptions options;
  options.isolate = true;
  options.time_limit_seconds = time_limit_seconds;
  return options;
}

// Byte for byte: floats compared by their bits (an in-process import and the child run the
// same code on the same file, so nothing may differ at all).
template <typename T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool same_material(const Material& a, const Material& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_same_texture(const Texture2D* a, const Texture2D* b) {
  ASSERT_EQ(a == nullptr, b == nullptr);
  if (a == nullptr) return;
  EXPECT_EQ(a->format, b->format);
  EXPECT_EQ(a->min_filter, b->min_filter);
  EXPECT_EQ(a->mag_filter, b->mag_filter);
  EXPECT_EQ(a->wrap_s, b->wrap_s);
  EXPECT_EQ(a->wrap_t, b->wrap_t);
  EXPECT_EQ(a->border_color, b->border_color);
  EXPECT_EQ(a->min_lod, b->min_lod);
  EXPECT_EQ(a->max_lod, b->max_lod);
  EXPECT_EQ(a->base_level, b->base_level);
  EXPECT_EQ(a->max_level, b->max_level);
  ASSERT_EQ(a->levels.size(), b->levels.size());
  for (std::size_t l = 0; l < a->levels.size(); ++l) {
    EXPECT_EQ(a->levels[l].width, b->levels[l].width) << "level " << l;
    EXPECT_EQ(a->levels[l].height, b->levels[l].height) << "level " << l;
    EXPECT_TRUE(same_bytes(a->levels[l].texels, b->levels[l].texels)) << "level " << l;
  }
}

void expect_same_model(const Model& a, const Model& b) {
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.warnings, b.warnings);
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (std::size_t m = 0; m < a.meshes.size(); ++m) {
    SCOPED_TRACE("mesh " + std::to_string(m));
    const Mesh& x = a.meshes[m];
    const Mesh& y = b.meshes[m];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.material_name, y.material_name);
    EXPECT_TRUE(same_material(x.material, y.material));
    EXPECT_TRUE(same_bytes(x.positions, y.positions));
    EXPECT_TRUE(same_bytes(x.normals, y.normals));
    EXPECT_TRUE(same_bytes(x.colors, y.colors));
    EXPECT_TRUE(same_bytes(x.texcoords, y.texcoords));
    EXPECT_EQ(x.indices, y.indices);
    expect_same_texture(x.texture.get(), y.texture.get());
  }
}

fs::path scratch(const std::string& name) {
  const fs::path dir = test::output_dir() / "isolated_import";
  fs::create_directories(dir);
  return dir / name;
}

fs::path write_file(const std::string& name, const std::string& bytes) {
  const fs::path path = scratch(name);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path;
}

// A model whose import warns: one triangle with a NaN corner beside a good one.
fs::path model_with_warnings() {
  return write_file("warns.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nf 1 2 3\nf 1 2 4\n");
}

std::vector<fs::path> models() {
  const fs::path s = test::shared_models_dir();
  const fs::path a = test::assimp_models_dir();
  return {s / "Duck.glb",  // an embedded PNG texture
          s / "suzanne.obj",
          s / "teapot.obj",
          a / "glTF2" / "BoxTextured-glTF" / "BoxTextured.gltf",  // a texture beside it
          a / "OBJ" / "spider.obj",                               // several meshes, materials
          a / "STL" / "Spider_binary.stl",
          a / "PLY" / "Wuson.ply",
          a / "OBJ" / "cube_with_vertexcolors.obj",
          "/usr/share/glmark2/models/horse.3ds",
          model_with_warnings()};
}

TEST(IsolatedImport, GivesExactlyTheModelOfAnImportInThisProcess) {
  std::size_t textured = 0, warned = 0;
  for (const fs::path& path : models()) {
    SCOPED_TRACE(path.string());
    ASSERT_TRUE(fs::exists(path)) << "scripts/install-deps.sh installs it";
    const Model here = load_model(path);
    const Model child = load_model(path, isolated(60.0));
    expect_same_model(here, child);
    for (const Mesh& mesh : child.meshes) textured += mesh.texture != nullptr;
    warned += !child.warnings.empty();
  }
  EXPECT_GE(textured, 2u);  // the comparison did cover textures and warnings
  EXPECT_GE(warned, 1u);
}

std::string error_of(const fs::path& path, const ImportOptions& options) {
  try {
    load_model(path, options);
  } catch (const Error& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(IsolatedImport, GivesTheSameErrorsAsAnImportInThisProcess) {
  const fs::path invalid = test::assimp_models_dir() / "invalid";
  for (const fs::path& path :
       {invalid / "malformed.obj", invalid / "empty.obj", invalid / "OutOfMemory.off",
        write_file("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"),
        write_file("random.stl", std::string("solid \x01\x02\xff garbage \0 more", 24)),
        scratch("missing.ply")}) {
    SCOPED_TRACE(path.string());
    const std::string here = error_of(path, {});
    EXPECT_EQ(here.rfind("cannot load model '", 0), 0u) << here;
    EXPECT_EQ(error_of(path, isolated()), here);
  }
}

// Sets SOFTGL_TEST_IMPORT_CHILD_FAULT for one scope; only the child reads it.
class ChildFault {
 public:
  explicit ChildFault(const char* fault) { setenv("SOFTGL_TEST_IMPORT_CHILD_FAULT", fault, 1); }
  ~ChildFault() { unsetenv("SOFTGL_TEST_IMPORT_CHILD_FAULT"); }
};

TEST(IsolatedImport, AChildThatDiesOrAnswersGarbageIsAnErrorNamingWhatHappened) {
  const fs::path model = test::shared_models_dir() / "suzanne.obj";
  const std::string prefix = "cannot load model '" + model.string() + "': ";
  const struct {
    const char* fault;
    std::string message;  // the whole message, or its start when it ends in "("
  } cases[] = {
      {"segv", prefix + "the importer crashed (SIGSEGV) while reading it"},
      {"abort", prefix + "the importer crashed (SIGABRT) while reading it"},
      {"exit-silently", prefix + "the importer ended without an answer"},
      {"garbage", prefix + "the importer's answer is unreadable ("},
      {"truncate", prefix + "the importer's answer is unreadable ("},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.fault);
    const ChildFault fault(c.fault);
    const std::string message = error_of(model, isolated(30.0));
    if (c.message.back() == '(') {
      EXPECT_EQ(message.rfind(c.message, 0), 0u) << message;
    } else {
      EXPECT_EQ(message, c.message);
    }
  }
}

TEST(IsolatedImport, TheParentNeverReadsTheTestFault) {
  const ChildFault fault("segv");
  EXPECT_FALSE(load_model(test::shared_models_dir() / "suzanne.obj").meshes.empty());
}

TEST(IsolatedImport, TheTimeLimitKillsAHangingChild) {
  const fs::path model = test::shared_models_dir() / "suzanne.obj";
  const ChildFault fault("hang");
  const auto start = std::chrono::steady_clock::now();
  const std::string message = error_of(model, isolated(0.5));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(message, "cannot load model '" + model.string() +
                         "': the importer took longer than 0.5 s; stopped");
  EXPECT_GE(seconds, 0.5);
  EXPECT_LT(seconds, 1.5);
}

TEST(IsolatedImport, BadTimeLimitsAreErrors) {
  const fs::path model = test::shared_models_dir() / "suzanne.obj";
  for (const double limit : {-1.0, std::nan(""), 1e300}) {
    EXPECT_EQ(error_of(model, isolated(limit)).rfind("load_model: time_limit_seconds", 0), 0u)
        << limit;
  }
}

// Real inputs on which Assimp 5.2.5 itself crashes or hangs (docs/ROBUSTNESS.md: the fuzzer's
// findings, which load_model's pre-screen now rejects before Assimp sees them). The child is
// given them directly, past the pre-screen.
fs::path regression_as_model_file(const char* name, const char* extension) {
  const fs::path input = test::source_dir() / "tests/regressions/fuzz_model_import" / name;
  std::ifstream in(input, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return write_file(std::string(name) + extension, bytes.substr(1));  // byte 0: the extension
}

std::string child_error(const fs::path& path, double time_limit_seconds) {
  try {
    scene::read_in_child(path, isolated(time_limit_seconds));
  } catch (const Error& error) {
    return error.what();
  }
  return "(loaded)";
}

TEST(IsolatedImport, RealAssimpCrashesAndHangsAreErrors) {
  // The crash comes after Assimp has read on past its buffer for a while (about a second in a
  // Release build on 2 shared cores): its limit leaves room for a loaded machine.
  const double crash_limit = kAddressSanitizer ? 5.0 : 30.0;
  const struct {
    const char* name;
    double limit;
    std::string what;  // what the importer does, after "cannot load model '...': "
  } cases[] = {
      {"ply-magic-followed-by-garbage", crash_limit,
       "the importer crashed (SIGSEGV) while reading it"},
      {"ply-mixed-case-magic-hangs-assimp", 1.0, "the importer took longer than 1 s; stopped"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path path = regression_as_model_file(c.name, ".ply");
    const std::string prefix = "cannot load model '" + path.string() + "': ";
    const std::string message = child_error(path, c.limit);
    // Assimp's bad read past its buffer is SIGSEGV or, where it lands in a mapping past the
    // end of the file, SIGBUS (seen on one machine under AddressSanitizer); either is the
    // crash reported by its signal's name. Under AddressSanitizer it may also be reported
    // (exit status 1), or Assimp reads on for longer than the limit.
    const bool crash = c.what.find("crashed") != std::string::npos;
    if (crash) {
      const std::string bus = prefix + "the importer crashed (SIGBUS) while reading it";
      EXPECT_TRUE(message == prefix + c.what || message == bus ||
                  (kAddressSanitizer &&
                   (message == prefix + "the importer failed (exit status 1) while reading it" ||
                    message == prefix + "the importer took longer than 5 s; stopped")))
          << message;
    } else {
      EXPECT_EQ(message, prefix + c.what);
    }
    // And the public entry point never lets Assimp see them.
    EXPECT_EQ(error_of(path, isolated(c.limit)), error_of(path, {}));
  }
}

std::size_t open_descriptors() {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator("/proc/self/fd"), fs::directory_iterator()));
}

TEST(IsolatedImport, LeavesNoChildProcessAndNoFileDescriptorBehind) {
  const fs::path model = test::assimp_models_dir() / "OBJ" / "box.obj";
  const std::size_t before = open_descriptors();
  for (const char* fault : {"", "segv", "abort", "hang", "garbage", "exit-silently"}) {
    const ChildFault set(fault);
    for (int i = 0; i < 3; ++i) {
      try {
        load_model(model, isolated(0.2));
      } catch (const Error&) {
      }
    }
  }
  EXPECT_EQ(open_descriptors(), before);
  // No child is left, not even a zombie: waitpid has nobody to wait for.
  errno = 0;
  EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

TEST(IsolatedImport, WorksWhileOtherThreadsAllocate) {
  // glibc's malloc takes its locks around fork(); the AddressSanitizer allocator of GCC 12 does
  // not, so a child forked while another thread allocates can wait forever for a lock nobody
  // will release (measured: the 30 s limit ended the first of 20 imports). The time limit is
  // the answer there; this test is about glibc.
  if (kAddressSanitizer) GTEST_SKIP() << "ASan's allocator is not fork-safe with threads";
  std::atomic<bool> stop{false};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&stop] {
      while (!stop) std::vector<int> v(1000 + std::rand() % 1000, 1);
    });
  }
  const fs::path model = test::shared_models_dir() / "suzanne.obj";
  const Model here = load_model(model);
  for (int i = 0; i < 20; ++i) {
    try {
      expect_same_model(load_model(model, isolated(30.0)), here);
    } catch (const Error& error) {
      ADD_FAILURE() << "import " << i << ": " << error.what();
    }
  }
  stop = true;
  for (std::thread& t : threads) t.join();
}

TEST(IsolatedImport, WorksWhenTheProgramIgnoresSigchld) {
  // With SIGCHLD ignored the kernel reaps children itself and waitpid cannot see the exit
  // status: the answer alone must do.
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  struct sigaction old {};
  sigaction(SIGCHLD, &ignore, &old);
  const fs::path model = test::shared_models_dir() / "suzanne.obj";
  const Model child = load_model(model, isolated(30.0));
  const std::string error =
      error_of(test::assimp_models_dir() / "invalid" / "malformed.obj", isolated(30.0));
  sigaction(SIGCHLD, &old, nullptr);
  expect_same_model(child, load_model(model));
  EXPECT_NE(error.find("OBJ: Invalid face index."), std::string::npos) << error;
}

}  // namespace
}  // namespace softgl
