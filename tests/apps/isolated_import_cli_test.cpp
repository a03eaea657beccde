// `softgl render` and `softgl info` import model files in a child process (--no-isolate and
// --import-time-limit): an importer that crashes or hangs is one line naming the file, exit
// code 1, and no output file.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "run_cli.hpp"
#include "support/test_data.hpp"

namespace softgl {
namespace {

namespace fs = std::filesystem;

// SOFTGL_TEST_IMPORT_CHILD_FAULT for the commands run in one scope (src/scene/
// isolated_import.hpp: only the importer's child process reads it).
class ChildFault {
 public:
  explicit ChildFault(const char* fault) { setenv("SOFTGL_TEST_IMPORT_CHILD_FAULT", fault, 1); }
  ~ChildFault() { unsetenv("SOFTGL_TEST_IMPORT_CHILD_FAULT"); }
};

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = test::output_dir() / "isolated_cli" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const fs::path kModel = test::shared_models_dir() / "suzanne.obj";

std::string one_line(const std::string& what) {
  return "softgl: cannot load model '" + kModel.string() + "': " + what + "\n";
}

TEST(IsolatedCli, ACrashingImporterIsOneLineExitOneAndNoOutput) {
  for (const auto& [fault, what] :
       {std::pair{"segv", "the importer crashed (SIGSEGV) while reading it"},
        std::pair{"abort", "the importer crashed (SIGABRT) while reading it"}}) {
    SCOPED_TRACE(fault);
    const ChildFault set(fault);
    const fs::path dir = fresh_dir(fault);
    const test::CliResult render = test::run_cli(
        "render '" + kModel.string() + "' --size 32x24 -o '" + (dir / "out.png").string() + "'");
    EXPECT_EQ(render.exit_code, 1);
    EXPECT_EQ(render.output, one_line(what));
    EXPECT_TRUE(fs::is_empty(dir));
    const test::CliResult info = test::run_cli("info '" + kModel.string() + "'");
    EXPECT_EQ(info.exit_code, 1);
    EXPECT_EQ(info.output, one_line(what));
  }
}

TEST(IsolatedCli, AHangingImporterIsStoppedAtTheTimeLimit) {
  const ChildFault set("hang");
  const fs::path dir = fresh_dir("hang");
  for (const std::string command : {"render", "info"}) {
    SCOPED_TRACE(command);
    const auto start = std::chrono::steady_clock::now();
    const std::string output =
        command == "render" ? " --size 32x24 -o '" + (dir / "out.png").string() + "'" : "";
    const test::CliResult r =
        test::run_cli(command + " '" + kModel.string() + "' --import-time-limit 1" + output);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.output, one_line("the importer took longer than 1 s; stopped"));
    EXPECT_LT(seconds, 3.0);
    EXPECT_TRUE(fs::is_empty(dir));
  }
}

TEST(IsolatedCli, NoIsolateImportsInTheProcessItself) {
  // The fault is the child's: with --no-isolate there is none, and the model loads.
  const ChildFault set("segv");
  const fs::path dir = fresh_dir("no_isolate");
  const test::CliResult r =
      test::run_cli("render '" + kModel.string() + "' --no-isolate --size 32x24 -o '" +
                    (dir / "out.png").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out.png"));
  EXPECT_EQ(test::run_cli("info --no-isolate '" + kModel.string() + "'").exit_code, 0);
}

TEST(IsolatedCli, IsolatedInfoPrintsWhatInProcessInfoPrints) {
  const std::string model = (test::shared_models_dir() / "Duck.glb").string();
  const test::CliResult isolated = test::run_cli("info '" + model + "'");
  EXPECT_EQ(isolated.exit_code, 0) << isolated.output;
  EXPECT_EQ(isolated.output, test::run_cli("info --no-isolate '" + model + "'").output);
}

TEST(IsolatedCli, BadTimeLimitsAreOneClearLine) {
  for (const char* limit : {"-1", "nan", "1e9"}) {
    const test::CliResult r =
        test::run_cli("info '" + kModel.string() + "' --import-time-limit " + limit);
    EXPECT_EQ(r.exit_code, 1) << limit << ": " << r.output;
    EXPECT_EQ(r.output.rfind("softgl: --import-time-limit: ", 0), 0u) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
}

}  // namespace
}  // namespace softgl
