// libFuzzer target: bytes -> a model file of the extension byte 0 picks -> softgl::load_model
// -> render_scene at 32x24. softgl::Error is an answer; anything else is a finding.
//
// Assimp runs in a child process by default, as `softgl render` runs it (ImportOptions::
// isolate): a crash, abort or hang inside Assimp is then an answer, which lets CI run this
// target without failing on Assimp's own bugs, and what is checked is the promise the
// command line makes: every input gets a picture or one error. The child's coverage does not
// reach libFuzzer (it counts in the child's copy of the counters), so softgl's conversion
// code is fuzzed without guidance there. Environment:
//   SOFTGL_FUZZ_IN_PROCESS=1        import in this process (for hunting Assimp's crashes and
//                                   for coverage of the conversion: every crash is a finding)
//   SOFTGL_FUZZ_IMPORTER_DEATHS=DIR save each input on which the isolated importer crashed,
//                                   failed or timed out in DIR, named by its hash, to replay
//                                   with SOFTGL_FUZZ_IN_PROCESS=1 (softgl's bug or Assimp's?)
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "fuzz_entries.hpp"

namespace {

softgl::fuzz::ImportMode mode_from_environment() {
  const char* in_process = std::getenv("SOFTGL_FUZZ_IN_PROCESS");
  const bool yes = in_process != nullptr && *in_process != '\0' && std::strcmp(in_process, "0");
  return yes ? softgl::fuzz::ImportMode::InProcess : softgl::fuzz::ImportMode::Isolated;
}

void save_importer_death(const std::uint8_t* data, std::size_t size) {
  const char* dir = std::getenv("SOFTGL_FUZZ_IMPORTER_DEATHS");
  if (dir == nullptr || *dir == '\0') return;
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ data[i]) * 1099511628211ull;
  char name[32];
  std::snprintf(name, sizeof name, "death-%016llx", static_cast<unsigned long long>(hash));
  std::filesystem::create_directories(dir);
  std::ofstream(std::filesystem::path(dir) / name, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const softgl::fuzz::ImportMode mode = mode_from_environment();
  const softgl::fuzz::ImportResult result = softgl::fuzz::run_model_import(data, size, mode);
  if (result.importer_died) save_importer_death(data, size);
  return 0;
}
