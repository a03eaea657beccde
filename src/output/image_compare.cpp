#include "output/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

namespace softgl::output {

std::optional<RawPicture> read_raw_picture(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  RawPicture p;
  in >> magic >> p.width >> p.height;
  in.get();
  if (!in || magic != "SOFTGLIMG" || p.width <= 0 || p.height <= 0 || p.width > 65536 ||
      p.height > 65536) {
    return std::nullopt;
  }
  p.rgba.resize(static_cast<std::size_t>(p.width) * static_cast<std::size_t>(p.height) * 4);
  in.read(reinterpret_cast<char*>(p.rgba.data()), static_cast<std::streamsize>(p.rgba.size()));
  if (!in) return std::nullopt;
  return p;
}

Agreement compare_pictures(const RawPicture& a, const RawPicture& b) {
  std::size_t close = 0;
  double squared = 0.0;
  const std::size_t bytes = std::min(a.rgba.size(), b.rgba.size());
  const std::size_t pixels = bytes / 4;
  if (pixels == 0) return {};
  for (std::size_t i = 0; i < pixels; ++i) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) {
      const int d = std::abs(int(a.rgba[4 * i + c]) - int(b.rgba[4 * i + c]));
      worst = std::max(worst, d);
      squared += double(d) * d;
    }
    if (worst <= 2) ++close;
  }
  const double mse = squared / double(bytes);
  return {double(close) / double(pixels),
          mse == 0.0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse)};
}

}  // namespace softgl::output
