#pragma once

namespace softgl {

// A window-space rectangle [x0, x1) x [y0, y1) in pixels, y up.
struct PixelRect {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
  bool operator==(const PixelRect&) const = default;
};

}  // namespace softgl
