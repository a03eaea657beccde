// libFuzzer target: bytes -> a sequence of GL 1.x and OSMesa calls on small OSMesa contexts,
// through the C entry points of libsoftgl_osmesa (linked statically); fuzz/fuzz_gl_entry.hpp
// says how. A crash, a sanitizer report, a leak or a timeout is a finding; so is a glGetError
// value that is no GL error code, which aborts so that libFuzzer saves the input.
//
// Environment: SOFTGL_FUZZ_GL_TRACE=1 prints every operation and GL error of the inputs run
// (for reading a finding); SOFTGL_FUZZ_GL_NO_WORKAROUNDS=1 makes the calls of the known,
// unfixed findings too (to check a fix: the inputs of build-fuzz/findings/ must then pass).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_gl_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const softgl::fuzz::GlRunOptions options = {
      .trace = std::getenv("SOFTGL_FUZZ_GL_TRACE") ? stderr : nullptr,
      .workarounds = std::getenv("SOFTGL_FUZZ_GL_NO_WORKAROUNDS") == nullptr,
  };
  const softgl::fuzz::GlRunResult r = softgl::fuzz::run_gl(data, size, options);
  if (!r.problem.empty()) {
    std::fprintf(stderr, "fuzz_gl: %s\n", r.problem.c_str());
    std::abort();
  }
  return 0;
}
