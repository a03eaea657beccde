// Replays every input of tests/regressions/fuzz_gl/ (what the GL fuzzer found, once fixed,
// and a few of its seeds) through fuzz_gl's own entry code (fuzz/fuzz_gl_entry.hpp) against
// libsoftgl_osmesa, in every build (plain and sanitized). The inputs run with the fuzz entry's
// workarounds for known findings switched off: a fixed finding replays exactly as found. A
// crash fails the test binary; the checks below are what the fuzz target aborts on.
#include "../../fuzz/fuzz_gl_entry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "support/test_data.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> regression_inputs() {
  std::vector<fs::path> files;
  for (const fs::directory_entry& e :
       fs::directory_iterator(softgl::test::source_dir() / "tests/regressions/fuzz_gl")) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FuzzRegressions, GlCallSequencesRunCleanlyAndLeaveNoContext) {
  const std::vector<fs::path> inputs = regression_inputs();
  ASSERT_FALSE(inputs.empty());
  for (const fs::path& input : inputs) {
    SCOPED_TRACE(input.filename().string());
    const std::vector<std::uint8_t> bytes = read_bytes(input);
    const auto start = std::chrono::steady_clock::now();
    const softgl::fuzz::GlRunResult r =
        softgl::fuzz::run_gl(bytes.data(), bytes.size(), {.workarounds = false});
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(r.problem.empty()) << r.problem;
    EXPECT_GT(r.ops, 0);
    EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
    EXPECT_LT(seconds, 5.0);  // the fuzzer gives an input 10 s, sanitizers on
  }
}

}  // namespace
