// Replays what the model-import fuzzer found (tests/regressions/fuzz_model_import/) the way CI
// now fuzzes it, with Assimp in a child (fuzz/fuzz_model_import.cpp's default): every input
// gets the answer it gets in this process (tests/pipeline/fuzz_regression_test.cpp replays
// them there, where a crash fails the binary), and none of them reaches a crash of the
// importer, since the pre-screen rejects or repairs them all before Assimp sees them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "../../fuzz/fuzz_entries.hpp"
#include "support/test_data.hpp"

namespace softgl {
namespace {

namespace fs = std::filesystem;

TEST(FuzzRegressions, ModelImportInputsGetTheSameAnswerWithAssimpInAChild) {
  std::size_t replayed = 0;
  for (const fs::directory_entry& entry :
       fs::directory_iterator(test::source_dir() / "tests/regressions/fuzz_model_import")) {
    if (!entry.is_regular_file()) continue;
    SCOPED_TRACE(entry.path().filename().string());
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                          std::istreambuf_iterator<char>()};
    const fuzz::ImportResult here = fuzz::run_model_import(bytes.data(), bytes.size());
    const fuzz::ImportResult child =
        fuzz::run_model_import(bytes.data(), bytes.size(), fuzz::ImportMode::Isolated);
    EXPECT_FALSE(child.importer_died) << child.message;
    EXPECT_EQ(child.outcome, here.outcome);
    EXPECT_EQ(child.message, here.message);
    ++replayed;
  }
  EXPECT_GE(replayed, 8u);
}

// What the fuzz target counts as the importer dying is what isolated_import.cpp says.
TEST(FuzzRegressions, AnImporterCrashIsAnAnswerForTheIsolatedFuzzEntry) {
  setenv("SOFTGL_TEST_IMPORT_CHILD_FAULT", "segv", 1);
  const std::vector<std::uint8_t> obj = {0, 'v', ' ', '0', ' ', '0', ' ', '0', '\n'};
  const fuzz::ImportResult r =
      fuzz::run_model_import(obj.data(), obj.size(), fuzz::ImportMode::Isolated);
  unsetenv("SOFTGL_TEST_IMPORT_CHILD_FAULT");
  EXPECT_EQ(r.outcome, fuzz::ImportOutcome::Rejected);
  EXPECT_TRUE(r.importer_died) << r.message;
  EXPECT_NE(r.message.find("the importer crashed (SIGSEGV)"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace softgl
