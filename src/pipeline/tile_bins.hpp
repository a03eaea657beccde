#pragma once
// The bins of a tiled draw's first pass (tiled_draw.cpp): the draw's area cut into square
// tiles, and for each fixed-size chunk of its primitives and each tile, the entries (a
// primitive, or a triangle set up once) that may touch the tile, in draw order. Each chunk
// fills its own bins, so the chunks bin in parallel, and a tile reads its bins chunk by chunk.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pipeline/work_lists.hpp"
#include "softgl/rect.hpp"

namespace softgl::pipeline {

// Wide tiles: a tile's rows are 16 blocks of 16 lanes, for the per-row and per-triangle work
// (block constants, row runs, a record's edges) to spread over, and its colour and depth
// (256 KB) still fit the second-level cache (1 MB on the Zen 5 machine). 128 x 128 had beaten
// 64 x 64 (the layers, two threads: 25.7 -> 21.8 ms); 256 x 128 against 128 x 128, round
// robins of frame_bench at 1920x1080, median of the rounds' ratios of the fastest frames:
// sphere_6k Gouraud one thread 0.967-0.974, two 0.977, flat 0.975; the layers 0.954,
// sphere_1m 0.983, the dragon 0.987, the bunny Gouraud two threads 0.981-0.986, one 0.993,
// flat 0.981, but its Phong 1.012-1.015; tiny_1m equal. 64 x 64 lost 5-7%, 256 x 256 and
// 512 x 64 won on one scene and lost on another, 512 x 128 lost on sphere_6k Phong (+3%).
inline constexpr int kTileWidth = 256, kTileHeight = 128;  // pixels

// Pass 1's unit of work: a chunk of primitives, or on two threads or more a unit that
// tiled_draw.cpp's lay_out_chunks gives to a thread whole or, at the end of each thread's
// run, in quarters. 4096, not 16384: the bunny's 69,666 primitives made 5 chunks, 3 for one
// thread and 1.25 for the other, and sphere_6k's 6,240 one chunk, so one thread binned them
// all (sphere_6k, 2 threads, min frame of 4 interleaved runs: 6.08 ms with 16384, 5.69 with
// 4096).
inline constexpr std::size_t kChunkPrimitives = 4096;

struct TileGrid {
  PixelRect area;  // the draw's clip rect
  int columns = 0, rows = 0;

  static TileGrid over(const PixelRect& area) {
    return {area, (area.x1 - area.x0 + kTileWidth - 1) / kTileWidth,
            (area.y1 - area.y0 + kTileHeight - 1) / kTileHeight};
  }
  std::size_t count() const { return static_cast<std::size_t>(columns) * rows; }
  PixelRect tile(int index) const {
    const int tx = index % columns, ty = index / columns;
    const int x0 = area.x0 + tx * kTileWidth, y0 = area.y0 + ty * kTileHeight;
    return {x0, y0, std::min(x0 + kTileWidth, area.x1), std::min(y0 + kTileHeight, area.y1)};
  }
};

// The tiles [tx0, tx1) x [ty0, ty1) that a primitive may write. One that writes nothing but
// still goes through the stages in the serial loop (and is counted there: accepted, culled,
// set up) gets tile 0 alone; `rejected` marks one the serial loop rejects on its outcodes.
struct TileRange {
  int tx0 = 0, ty0 = 0, tx1 = 1, ty1 = 1;
  bool skipped = false;   // a vertex is not finite: no stage looks at it
  bool rejected = false;  // trivially rejected (the text's case 2)
};

// The tiles that pixels `bounds` (inside the grid's area) fall in.
inline TileRange tiles_of_bounds(const TileGrid& grid, const PixelRect& bounds) {
  const PixelRect& a = grid.area;
  return {(bounds.x0 - a.x0) / kTileWidth,
          (bounds.y0 - a.y0) / kTileHeight,
          (bounds.x1 - 1 - a.x0) / kTileWidth + 1,
          (bounds.y1 - 1 - a.y0) / kTileHeight + 1,
          false,
          false};
}

class TileBins {
 public:
  // Bins for `chunks` chunks over `grid`, each to be emptied by clear_chunk before its
  // entries are added; their memory is kept for the next draw.
  void reset(const TileGrid& grid, std::size_t chunks) {
    grid_ = grid;
    tiles_ = grid.count();
    chunks_ = chunks;
    if (bins_.size() < chunks * tiles_) bins_.resize(chunks * tiles_);
  }
  // Empties the chunk's bins, on the thread that fills them; with `claim`, their lines first
  // claimed for its writes (claim_lines: the last draw's tiles read them on any thread).
  void clear_chunk(std::size_t chunk, bool claim) {
    for (std::size_t tile = 0; tile < tiles_; ++tile) {
      std::vector<std::uint32_t>& bin = bins_[chunk * tiles_ + tile];
      if (claim) claim_lines(bin.data(), bin.size() * sizeof(std::uint32_t));
      bin.clear();
    }
  }
  // Appends `entry` to the chunk's bin of every tile of `r`. Calls for different chunks may
  // run at once; for one chunk, in draw order.
  void add(std::size_t chunk, const TileRange& r, std::uint32_t entry) {
    for (int ty = r.ty0; ty < r.ty1; ++ty) {
      for (int tx = r.tx0; tx < r.tx1; ++tx) {
        bins_[chunk * tiles_ + static_cast<std::size_t>(ty * grid_.columns + tx)].push_back(entry);
      }
    }
  }
  const std::vector<std::uint32_t>& bin(std::size_t chunk, std::size_t tile) const {
    return bins_[chunk * tiles_ + tile];
  }
  // Whether any chunk's entries may touch the tile.
  bool touched(std::size_t tile) const {
    for (std::size_t chunk = 0; chunk < chunks_; ++chunk) {
      if (!bin(chunk, tile).empty()) return true;
    }
    return false;
  }
  const TileGrid& grid() const { return grid_; }
  std::size_t tiles() const { return tiles_; }
  std::size_t chunks() const { return chunks_; }

 private:
  TileGrid grid_;
  std::size_t tiles_ = 0, chunks_ = 0;
  std::vector<std::vector<std::uint32_t>> bins_;  // [chunk * tiles + tile]
};

}  // namespace softgl::pipeline
