#pragma once
// softgl's one entry point into the graphics pipeline of the course text (slide 4): vertex
// processing, primitive assembly, clipping, culling, rasterization, fragment processing and
// output merging, for one draw.
#include "softgl/draw.hpp"
#include "softgl/framebuffer.hpp"

namespace softgl {

// How a draw is run; nothing here changes a pixel or a count.
struct DrawExecution {
  // 1: on the calling thread. n > 1: vertex processing, binning and the screen tiles of the
  // primitive stages on up to n threads (oneTBB); the picture and DrawStats are identical
  // byte for byte for every n. The textbook scanline rasterizer always runs on one thread.
  int threads = 1;
  // false: the primitives in one loop over the whole target on the calling thread, whatever
  // `threads` says: the reference the tiled draws are tested against (the same bytes and
  // counts). The textbook scanline rasterizer always draws so.
  bool tiles = true;
};

// The machine's hardware threads (at least 1, at most 256): the default thread count of the
// CLI and the GL layer.
int hardware_thread_count();

// Runs `call` through every stage into `target`. Throws softgl::Error on a malformed call
// (no state, an index out of range, a viewport larger than Framebuffer::kMaxDimension).
void draw(const DrawCall& call, Framebuffer& target, DrawStats* stats = nullptr,
          const DrawExecution& execution = {});

}  // namespace softgl
