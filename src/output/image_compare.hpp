#pragma once
// Comparing two RGBA8 pictures the way the differential tests and the benchmarks do, and the
// raw picture file the GL test programs write ("SOFTGLIMG <w> <h>\n", then w*h RGBA bytes,
// bottom row first; tests/gl/programs/common.h).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace softgl::output {

struct RawPicture {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

// The picture in `path`, or nothing when it is missing, truncated or not a raw picture.
std::optional<RawPicture> read_raw_picture(const std::filesystem::path& path);

// The two metrics: the share of pixels whose every channel is within 2/255, and the PSNR over
// all channels (peak 255; identical pictures count as 99 dB).
struct Agreement {
  double within_2 = 0.0;
  double psnr = 0.0;
};

// `a` and `b` must have the same size.
Agreement compare_pictures(const RawPicture& a, const RawPicture& b);

}  // namespace softgl::output
