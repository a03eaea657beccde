// Binning and tiles. Pass 1 (parallel over chunks of consecutive primitives): each
// primitive's conservative window-space bounding box, widened for wide lines and large
// points, gives the tiles it may touch; it is appended to that tile's list for its chunk.
// Pass 2 (parallel over tiles): a tile walks the chunks in order and draws each listed
// primitive through the usual stages with its writes limited to the tile
// (DrawContext::tile_rect). A tile so draws its primitives in draw order however the
// chunks fall (lay_out_chunks), and the picture and the counts do not depend on the thread
// count.
#include "pipeline/tiled_draw.hpp"

#include "pipeline/tiny_triangles.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <vector>

namespace softgl::pipeline {

namespace {

// A bin entry with this bit names a prepared triangle of the chunk's records, with the next
// one a prepared fragment of the chunk's fragments, with both a compact triangle of the
// chunk's compact records, else a primitive (tiled draws hold fewer than 2^30 primitives:
// kMaxTiledPrimitives; a chunk fewer records, fragments and compact triangles).
constexpr std::uint32_t kRecordBit = 0x80000000u;
constexpr std::uint32_t kFragmentBit = 0x40000000u;
constexpr std::uint32_t kCompactBits = kRecordBit | kFragmentBit;
static_assert(kMaxTiledPrimitives <= kFragmentBit);

enum class EntryKind { Primitive, Record, Fragment, Compact };
inline EntryKind kind_of(std::uint32_t entry) {
  switch (entry & kCompactBits) {
    case kRecordBit:
      return EntryKind::Record;
    case kFragmentBit:
      return EntryKind::Fragment;
    case kCompactBits:
      return EntryKind::Compact;
    default:
      return EntryKind::Primitive;
  }
}
inline std::uint32_t index_of(std::uint32_t entry) {
  return entry & ~kCompactBits;
}

TileRange tiles_of(const DrawContext& ctx, const TileGrid& grid, std::span<const VertexCodes> codes,
                   const assembly::Primitive& p) {
  clip::Outcode all_outside = 0xff, needs_clipping = 0;
  std::uint8_t all_user_outside = 0xff;
  for (int k = 0; k < p.count; ++k) {
    const VertexCodes& c = codes[p.v[k]];
    if (!c.valid) return {.skipped = true};
    all_outside &= c.view_volume;
    all_user_outside &= c.user;
    needs_clipping |= c.guard_band | c.user;
  }
  if (all_outside != 0 || all_user_outside != 0) return {.rejected = true};
  const PixelRect& a = grid.area;
  PixelRect box = a;
  if (needs_clipping == 0) {
    // Inside the guard band: every vertex has a window position, and the primitive lies in
    // their bounding box, widened by what a wide line or a large point adds around it.
    float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (int k = 0; k < p.count; ++k) {
      if (!codes[p.v[k]].windowed) return {};  // dropped in the stage
      const glm::vec2 xy = ctx.window_vertices[p.v[k]].xy;
      x0 = std::min(x0, xy.x), y0 = std::min(y0, xy.y);
      x1 = std::max(x1, xy.x), y1 = std::max(y1, xy.y);
    }
    const float margin =
        std::max(ctx.state.line_width, ctx.state.point_size) * 0.5f + 2.0f;  // + rounding
    // Clamped in float first: a point of size 1e30 must not overflow the conversion.
    const auto to_int = [](float v, int lo, int hi) {
      return static_cast<int>(std::clamp(v, static_cast<float>(lo), static_cast<float>(hi)));
    };
    box.x0 = to_int(std::floor(x0 - margin), a.x0, a.x1);
    box.y0 = to_int(std::floor(y0 - margin), a.y0, a.y1);
    box.x1 = to_int(std::ceil(x1 + margin) + 1.0f, a.x0, a.x1);
    box.y1 = to_int(std::ceil(y1 + margin) + 1.0f, a.y0, a.y1);
    if (box.x0 >= box.x1 || box.y0 >= box.y1) return {};  // off the target: writes nothing
  }
  return tiles_of_bounds(grid, box);
}

// On two threads or more, pass 1 asks for the lines of the compact records this many
// records ahead of the lanes' next batch to be written (ask_lines_for_writing): the last
// draw's pass 2 may have read them on another core. About two batches' records (bunny
// Gouraud, two threads: 8 to 24 ahead measured alike, 16 the best by a little).
constexpr std::size_t kCompactAskedAhead = 16;

// A run of a bin's record entries is drawn by one call (draw_prepared_small_triangles),
// up to this many at a time.
constexpr std::size_t kRecordRun = 32;

// A tile's time in microseconds into *out (when given) as it ends, however it ends.
class TileTimer {
 public:
  explicit TileTimer(float* out)
      : out_(out),
        started_(out != nullptr ? std::chrono::steady_clock::now()
                                : std::chrono::steady_clock::time_point{}) {}
  ~TileTimer() {
    if (out_ != nullptr) {
      *out_ = std::chrono::duration<float, std::micro>(std::chrono::steady_clock::now() - started_)
                  .count();
    }
  }
  TileTimer(const TileTimer&) = delete;
  TileTimer& operator=(const TileTimer&) = delete;

 private:
  float* out_;
  std::chrono::steady_clock::time_point started_;
};

// The growing scratch of a context (its spans and clipped vertices), lent by the thread for
// the context's life: a tile's fresh context would otherwise grow its own in every draw
// (sphere_6k Gouraud, one thread: about 550 allocations a frame, valgrind's heap summary).
class ThreadScratch {
 public:
  explicit ThreadScratch(DrawContext& ctx) : ctx_(ctx) { swap(); }
  ~ThreadScratch() { swap(); }
  ThreadScratch(const ThreadScratch&) = delete;
  ThreadScratch& operator=(const ThreadScratch&) = delete;

 private:
  void swap() {
    thread_local std::vector<Span> spans;
    thread_local std::vector<ClipVertex> clipped;
    ctx_.spans.swap(spans);
    ctx_.clipped.swap(clipped);
  }
  DrawContext& ctx_;
};

// The Phong values (TinyBatch::phong_values) of the fragments of lane j, appended to `out` in
// the order its fragments were binned. Out of line, as is draw_phong_fragment_run: the
// Gouraud and flat loops they sit in measured 3-4% slower with them inlined (tiny_1m).
[[gnu::noinline]] void keep_phong_values(const TinyBatch& lanes, std::size_t j,
                                         std::vector<PhongFragmentValues>& out) {
  for (int s = 0; s < kMaxPreparedFragments; ++s) {
    if (((lanes.covered[j] >> s) & 1u) == 0) continue;
    PhongFragmentValues& values = out.emplace_back();
    for (int c = 0; c < 3; ++c) {
      values.point[c] = lanes.phong_values[s][c][j];
      values.normal[c] = lanes.phong_values[s][3 + c][j];
    }
  }
}

// A run of `count` fragment entries of a Phong draw's bin (draw_prepared_phong_fragments).
[[gnu::noinline]] void draw_phong_fragment_run(DrawContext& ctx, const std::uint32_t* entries,
                                               std::size_t count,
                                               const std::vector<PreparedFragment>& made,
                                               const std::vector<PhongFragmentValues>& values) {
  draw_prepared_phong_fragments(
      ctx, count,
      [&](std::size_t j) -> const PreparedFragment& { return made[entries[j] & ~kFragmentBit]; },
      [&](std::size_t j) -> const PhongFragmentValues& {
        return values[entries[j] & ~kFragmentBit];
      });
}

// Pass 2's tiles in a list a thread (parallel_for_lists): bands of consecutive tiles (rows
// of the frame) of about equal cost, a tile's cost its time in the previous draw over the
// same grid (`times`), else its bin entries and a clear. So a scene drawn again gives each
// thread the same tiles, whose pixels stay in its caches, and the threads seldom take
// another's tile. The bands go to the threads in order or in reverse, whichever draws more
// of the entries on the thread that made them in pass 1 (a thread's chunks are the same run
// of consecutive chunks draw after draw: parallel_for_range): a mesh whose triangles run
// from the bottom of the frame to the top then keeps its records on their core. In reverse
// only where that keeps a quarter more entries on their thread: a draw near even (the bunny,
// the layers: within 10% either way from frame to frame) keeps its order, and so its
// threads' tiles.
constexpr double kReverseMargin = 1.25;

void order_tiles(const TileBins& bins, std::span<const float> times, const WorkLists& chunk_lists,
                 int threads, WorkLists& out) {
  const std::size_t tiles = bins.tiles(), chunks = bins.chunks();
  const auto n = static_cast<std::size_t>(threads);
  thread_local std::vector<double> kept_costs;
  thread_local std::vector<std::uint8_t> kept_chunk_thread;
  std::vector<double>& costs = kept_costs;
  std::vector<std::uint8_t>& chunk_thread = kept_chunk_thread;  // its list in pass 1
  costs.resize(tiles);
  double total = 0.0;
  for (std::size_t tile = 0; tile < tiles; ++tile) {
    double cost = 0.0;
    if (times.size() == tiles) {
      cost = times[tile];
    } else {  // a clear costs about as much as drawing some 32 small triangles
      cost = 32.0;
      for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
        cost += static_cast<double>(bins.bin(chunk, tile).size());
      }
    }
    costs[tile] = cost;
    total += cost;
  }
  out.items.resize(tiles);
  out.starts.assign(n + 1, 0);
  double sum = 0.0;
  std::size_t run = 1;  // band k starts past the tile where the sum reaches k / n of the total
  for (std::size_t tile = 0; tile < tiles; ++tile) {
    out.items[tile] = static_cast<std::uint32_t>(tile);
    sum += costs[tile];
    while (run < n && sum >= total * static_cast<double>(run) / static_cast<double>(n)) {
      out.starts[run++] = static_cast<std::uint32_t>(tile + 1);
    }
  }
  for (; run <= n; ++run) out.starts[run] = static_cast<std::uint32_t>(tiles);
  if (n < 2) return;
  // Each chunk's thread: its list in pass 1 (lay_out_chunks).
  chunk_thread.resize(chunks);
  for (std::size_t list = 0; list < chunk_lists.lists(); ++list) {
    for (std::uint32_t k = chunk_lists.starts[list]; k < chunk_lists.starts[list + 1]; ++k) {
      chunk_thread[chunk_lists.items[k]] = static_cast<std::uint8_t>(std::min(list, n - 1));
    }
  }
  // The entries band b would draw on the thread that made them: in order (thread b) and in
  // reverse (thread n - 1 - b).
  double in_order = 0.0, reversed = 0.0;
  for (std::size_t band = 0; band < n; ++band) {
    for (std::uint32_t tile = out.starts[band]; tile < out.starts[band + 1]; ++tile) {
      for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
        const auto entries = static_cast<double>(bins.bin(chunk, tile).size());
        if (chunk_thread[chunk] == band) in_order += entries;
        if (chunk_thread[chunk] == n - 1 - band) reversed += entries;
      }
    }
  }
  if (reversed <= kReverseMargin * in_order) return;
  // Band n - 1 - t to thread t: the tiles' order reversed band by band.
  thread_local std::vector<std::uint32_t> kept_items, kept_starts;
  std::vector<std::uint32_t>& items = kept_items;
  std::vector<std::uint32_t>& starts = kept_starts;
  items.clear();
  starts.assign(1, 0);
  for (std::size_t t = 0; t < n; ++t) {
    const std::size_t band = n - 1 - t;
    for (std::uint32_t tile = out.starts[band]; tile < out.starts[band + 1]; ++tile) {
      items.push_back(tile);
    }
    starts.push_back(static_cast<std::uint32_t>(items.size()));
  }
  out.items.swap(items);
  out.starts.swap(starts);
}

void dispatch(DrawContext& ctx, std::span<const ClipVertex> vertices,
              std::span<const VertexCodes> codes, const assembly::Primitive& p) {
  switch (p.count) {
    case 3:
      draw_triangle(ctx, vertices, codes, p);
      break;
    case 2:
      draw_line(ctx, vertices, codes, p);
      break;
    default:
      draw_point(ctx, vertices, codes, p);
      break;
  }
}

// The separate triangles pass 1 makes the vertices of at a time (SeparateTriangles): 3072
// window vertices and codes, about 210 KB, stay in the 512 KB L2 from their making to their
// triangles (tiny_1m, one thread: 256 at a time was slower, 2048 and 4096 no faster).
constexpr std::size_t kSeparateTrianglesAtATime = 1024;

// An indexed draw's primitives are offered to the lanes (tiny_triangles.hpp) again this many
// primitives after a batch of them left most to the scalar path (clipped, long or two-sided
// back-facing triangles): those would pay for the lanes and then for prepare_triangle, and
// the lanes' gathers cost more cycles than their instructions show (measured when the lanes
// still left every larger triangle to prepare_triangle: the 1M sphere 9% slower without it).
constexpr std::size_t kSkipLanesAfterScalarBatch = 8 * kTinyBatch;

// Pass 1's chunks: runs of kChunkPrimitives primitives ("units"); on more than one thread the
// units go to the threads in runs of consecutive units of about equal time in the last draw
// (`unit_times`, when it had as many; else of as many units), so that a thread keeps the same
// part of a mesh draw after draw and seldom takes another's chunks, and the last kFineUnits
// units of each run are cut into chunks of kFineChunkPrimitives: a thread that has drawn its
// own run takes chunks from the back of another's, and a bunny's unit takes ~100 us on two
// threads, which the threads ended that far apart. (Where the chunks fall changes no picture
// or count: pass 2 walks every chunk's entries in primitive order, and a primitive makes the
// same pixels and counts through the lanes as one at a time.)
constexpr std::size_t kFineUnits = 2, kFineChunkPrimitives = kChunkPrimitives / 4;

constexpr std::size_t units_of(std::size_t primitives) {
  return (primitives + kChunkPrimitives - 1) / kChunkPrimitives;
}

void lay_out_chunks(std::size_t primitives, int threads, std::span<const float> unit_times,
                    std::vector<std::size_t>& starts, WorkLists& lists) {
  const std::size_t units = units_of(primitives);
  const std::size_t runs = std::max<std::size_t>(range_runs(units, threads), 1);
  // run_starts[k]: run k's first unit; runs of about equal time, each ending at the unit
  // boundary nearest its share.
  thread_local std::vector<std::size_t> kept_run_starts;
  std::vector<std::size_t>& run_starts = kept_run_starts;
  run_starts.assign(1, 0);
  const bool timed = unit_times.size() == units;
  const auto cost = [&](std::size_t unit) { return timed ? double{unit_times[unit]} : 1.0; };
  double total = 0.0;
  for (std::size_t unit = 0; unit < units; ++unit) total += cost(unit);
  double sum = 0.0;
  for (std::size_t unit = 0; unit < units; ++unit) {
    while (run_starts.size() < runs &&
           sum + 0.5 * cost(unit) >=
               total * static_cast<double>(run_starts.size()) / static_cast<double>(runs)) {
      run_starts.push_back(unit);
    }
    sum += cost(unit);
  }
  while (run_starts.size() <= runs) run_starts.push_back(units);
  starts.assign(1, 0);
  lists.items.clear();
  lists.starts.assign(1, 0);
  for (std::size_t run = 0; run < runs; ++run) {
    const std::size_t first = run_starts[run], last = run_starts[run + 1];
    const std::size_t fine_from = runs > 1 ? last - std::min(last - first, kFineUnits) : last;
    const std::size_t end = std::min(primitives, last * kChunkPrimitives);
    for (std::size_t at = first * kChunkPrimitives; at < end;) {
      const bool fine = at >= fine_from * kChunkPrimitives;
      at = std::min(end, at + (fine ? kFineChunkPrimitives : kChunkPrimitives));
      lists.items.push_back(static_cast<std::uint32_t>(starts.size() - 1));
      starts.push_back(at);
    }
    lists.starts.push_back(static_cast<std::uint32_t>(lists.items.size()));
  }
}

// draw_primitives_tiled (`source`, `vertex_limit`), or with `separate`
// draw_separate_triangles_tiled: false when a separate triangle needs clipping, before
// anything is drawn.
bool draw_tiled(DrawContext& ctx, std::span<const ClipVertex> vertices,
                std::span<const VertexCodes> codes, const assembly::PrimitiveSource* source,
                std::size_t vertex_limit, const SeparateTriangles* separate, int threads) {
  const TileGrid grid = TileGrid::over(ctx.clip_rect);
  const std::size_t tiles = grid.count();
  const std::size_t primitive_count = separate != nullptr ? separate->count : source->count();
  // Pass 1's chunks (chunk c: primitives chunk_starts[c] .. chunk_starts[c + 1] - 1) in a
  // list a thread, laid out from the time each run of kChunkPrimitives took in the last draw
  // of as many (lay_out_chunks; kept by the calling thread, each chunk writes its own time).
  thread_local std::vector<std::size_t> kept_chunk_starts;
  thread_local std::vector<float> kept_unit_times, kept_chunk_times;
  thread_local WorkLists kept_chunk_lists;
  std::vector<std::size_t>& chunk_starts = kept_chunk_starts;
  std::vector<float>& unit_times = kept_unit_times;
  std::vector<float>& chunk_times = kept_chunk_times;
  WorkLists& chunk_lists = kept_chunk_lists;
  const bool time_passes = pass_threads(threads) > 1;
  lay_out_chunks(primitive_count, pass_threads(threads), unit_times, chunk_starts, chunk_lists);
  const std::size_t chunks = chunk_starts.size() - 1;
  chunk_times.assign(chunks, 0.0f);

  // Pass 1: the bins (TileBins) list each chunk's primitives that may touch each tile;
  // owner[primitive] is the first of its tiles, the one that counts it. A triangle the span
  // loop draws is set up here, once (prepare_triangle), into the chunk's records, and its bin
  // entries name the record (kRecordBit) instead of the primitive.
  // Kept by the calling thread between draws, cleared with their capacity kept (named through
  // plain references: in the worker threads' lambdas a thread_local would be their own).
  thread_local TileBins kept_bins;
  thread_local std::vector<std::uint32_t> kept_owner;
  thread_local std::vector<std::vector<PreparedTriangle>> kept_records;
  thread_local std::vector<std::vector<CompactTriangle>> kept_compact;
  thread_local std::vector<std::vector<PreparedFragment>> kept_fragments;
  thread_local std::vector<std::vector<PhongFragmentValues>> kept_phong_values;
  TileBins& bins = kept_bins;
  std::vector<std::uint32_t>& owner = kept_owner;
  std::vector<std::vector<PreparedTriangle>>& records = kept_records;
  // The lanes' records (CompactTriangle), by chunk; `records` are prepare_triangle's.
  std::vector<std::vector<CompactTriangle>>& compact = kept_compact;
  std::vector<std::vector<PreparedFragment>>& fragments = kept_fragments;
  // Phong draws: the values of fragments[chunk][i] at phong_values[chunk][i].
  std::vector<std::vector<PhongFragmentValues>>& phong_values = kept_phong_values;
  bins.reset(grid, chunks);
  // Sized, not filled: owner[i] is read only for a primitive entry of the bins, and pass 1
  // writes it before binning the primitive (a fill was 4 MB written on one thread for 1M
  // primitives every draw).
  if (separate == nullptr && owner.size() < primitive_count) owner.resize(primitive_count);
  const bool prepare = prepares_triangles(ctx);
  // Tiny triangles settled kTinyBatch at a time in lanes (tiny_triangles.hpp), the rest one
  // at a time.
  const bool tiny_lanes = prepare && prepares_tiny_triangles(ctx);
  if (separate != nullptr && !prepare) return false;
  std::atomic<bool> needs_clipping{false};  // a separate triangle: drawn the usual way
  std::atomic<bool> bad_index{false};       // a primitive names a vertex beyond vertex_limit
  if (prepare && records.size() < chunks) records.resize(chunks);
  if (tiny_lanes && compact.size() < chunks) compact.resize(chunks);
  if (prepare && fragments.size() < chunks) fragments.resize(chunks);
  const bool phong_fragments = tiny_lanes && ctx.state.shading == ShadingModel::Phong;
  if (phong_fragments && phong_values.size() < chunks) phong_values.resize(chunks);
  std::vector<DrawStats> chunk_stats(chunks);
  // How many records each chunk prepared in the last draw, for claim_lines and
  // ask_lines_for_writing (kept by the calling thread; each chunk writes its own entry).
  thread_local std::vector<std::uint32_t> kept_last_records, kept_last_compact;
  std::vector<std::uint32_t>& last_records = kept_last_records;
  std::vector<std::uint32_t>& last_compact = kept_last_compact;
  if (prepare && last_records.size() < chunks) last_records.resize(chunks, 0);
  if (tiny_lanes && last_compact.size() < chunks) last_compact.resize(chunks, 0);
  // Two threads or more: a chunk's lines may have been read by another core.
  const bool claim = pass_threads(threads) > 1;
  parallel_for_lists(chunk_lists, threads, [&](std::size_t chunk) {
    const TileTimer chunk_timer(time_passes ? &chunk_times[chunk] : nullptr);
    const std::size_t begin = chunk_starts[chunk], end = chunk_starts[chunk + 1];
    DrawContext counting(ctx.state, ctx.target, chunk_stats[chunk]);
    static_cast<DrawConstants&>(counting) = ctx;
    std::vector<PreparedTriangle>* chunk_records = prepare ? &records[chunk] : nullptr;
    std::vector<CompactTriangle>* chunk_compact = tiny_lanes ? &compact[chunk] : nullptr;
    std::vector<PreparedFragment>* chunk_fragments = prepare ? &fragments[chunk] : nullptr;
    std::vector<PhongFragmentValues>* chunk_phong =
        phong_fragments ? &phong_values[chunk] : nullptr;
    // What this chunk writes, emptied (their capacity kept), their lines claimed first
    // where the last draw's pass 2 may have read them on another core (claim_lines).
    bins.clear_chunk(chunk, claim);
    if (chunk_fragments != nullptr) {
      if (claim)
        claim_lines(chunk_fragments->data(), chunk_fragments->size() * sizeof(PreparedFragment));
      chunk_fragments->clear();
    }
    if (chunk_phong != nullptr) {
      if (claim)
        claim_lines(chunk_phong->data(), chunk_phong->size() * sizeof(PhongFragmentValues));
      chunk_phong->clear();
    }
    std::uint32_t prepared = 0, compacted = 0;  // records and compact records made
    if (claim && chunk_records != nullptr) {    // as many records as the last draw's
      const std::size_t expected =
          std::min<std::size_t>(last_records[chunk], chunk_records->size());
      claim_lines(chunk_records->data(), expected * sizeof(PreparedTriangle));
    }
    // The compact records before `asked_for` have had their lines asked for writing
    // (settle_in_lanes).
    std::size_t asked_for = 0;
    // The chunk's record counts, for the next draw's claims.
    struct KeepCount {
      std::vector<std::uint32_t>* counts;
      std::size_t chunk;
      const std::uint32_t& made;
      ~KeepCount() {
        if (counts != nullptr) (*counts)[chunk] = made;
      }
    } const keep_count{prepare ? &last_records : nullptr, chunk, prepared},
        keep_compact_count{tiny_lanes ? &last_compact : nullptr, chunk, compacted};
    TinyFragments tiny;
    TinyBatch lanes;
    TinyCorners corners;
    std::uint32_t lanes_first_record = 0;  // the batch's first compact record
    // Room for `more` records after the prepared ones. The chunk's records grow to what its
    // draws prepare and are kept, overwritten, by later draws: room for every primitive of
    // the chunk was 224 bytes a primitive (195 MB for the dragon, which prepares 16k
    // records a frame), first touched in the first frame.
    const auto make_room = [&](std::size_t more) {
      const std::size_t needed = prepared + more;
      if (chunk_records->size() < needed) {
        chunk_records->resize(std::max(needed, 2 * chunk_records->size()));
      }
    };
    // The primitives of `batch_corners` through the lanes, with their counts, their records
    // into the chunk's compact records (grown as make_room grows the others).
    const auto settle_in_lanes = [&](const std::span<const VertexCodes> of,
                                     const TinyCorners& batch_corners, std::size_t n) {
      if (chunk_compact->size() < compacted + n) {
        chunk_compact->resize(std::max(compacted + n, 2 * chunk_compact->size()));
      }
      if (claim) {  // the lines of the records kCompactAskedAhead ahead, as far as the last
                    // draw's (the others no other core has read)
        const std::size_t ahead =
            std::min({compacted + kCompactAskedAhead, std::size_t{last_compact[chunk]},
                      chunk_compact->size()});
        if (asked_for < ahead) {
          ask_lines_for_writing(chunk_compact->data() + asked_for,
                                (ahead - asked_for) * sizeof(CompactTriangle));
          asked_for = ahead;
        }
      }
      prepare_tiny_triangles(counting, of.data(), batch_corners, n, lanes,
                             chunk_compact->data() + compacted);
      lanes_first_record = compacted;
      compacted += lanes.records;
      DrawStats& counts = *counting.primitive_stats;
      counts.primitives_trivially_accepted += lanes.accepted;
      counts.triangles_culled += lanes.culled;
      counts.triangles_rasterized += lanes.rasterized;
      counts.primitives_trivially_rejected += lanes.rejected;
    };
    // A prepared fragment, to the tile of its pixel.
    const auto bin_fragment = [&](const PreparedFragment& f) {
      const auto entry = static_cast<std::uint32_t>(chunk_fragments->size());
      chunk_fragments->push_back(f);
      bins.add(chunk, tiles_of_bounds(grid, {f.x, f.y, f.x + 1, f.y + 1}), kFragmentBit | entry);
    };
    // Bins the record or fragments of primitive j of the lanes' batch; false: it is the
    // scalar path's.
    const auto bin_settled = [&](std::size_t j) {
      if (lanes.outcome[j] == TinyOutcome::Prepared) {
        const std::uint32_t record = lanes_first_record + lanes.record_slot[j];
        bins.add(chunk, tiles_of_bounds(grid, (*chunk_compact)[record].bounds()),
                 kCompactBits | record);
      } else if (lanes.outcome[j] == TinyOutcome::Fragments) {
        for (unsigned left = lanes.covered[j]; left != 0; left &= left - 1) {
          bin_fragment(lanes.fragment[std::countr_zero(left)][j]);
        }
        // A Phong draw's fragments all come from the lanes: their values in the same order.
        if (chunk_phong != nullptr) keep_phong_values(lanes, j, *chunk_phong);
      }
      return lanes.outcome[j] != TinyOutcome::Scalar;
    };
    // body(j) for the primitives j of the batch of n that are left to bin or draw, in order:
    // every one, or, where the lanes settled the batch (`settled`), those they did not finish.
    // A culled triangle or one covering no centre (three in four of tiny_1m's) costs no
    // branch on its outcome, which no predictor foresees. Stops where body returns false.
    const auto for_each_left = [&](bool settled, std::size_t n, const auto& body) {
      if (!settled) {
        for (std::size_t j = 0; j < n; ++j) {
          if (!body(j)) return;
        }
        return;
      }
      std::uint32_t left = 0;
      for (std::size_t j = 0; j < n; ++j) {
        left |= std::uint32_t{lanes.outcome[j] != TinyOutcome::Finished} << j;
      }
      for (; left != 0; left &= left - 1) {
        if (!body(static_cast<std::size_t>(std::countr_zero(left)))) return;
      }
    };
    // Bins what prepare_triangle made of a triangle; false: it needs the general path.
    const auto bin_prepared = [&](Preparation p, const PreparedTriangle& record) {
      if (p == Preparation::Prepared) {
        bins.add(chunk, tiles_of_bounds(grid, record.bounds), kRecordBit | prepared++);
      } else if (p == Preparation::Fragments) {  // in order
        for (int k = 0; k < tiny.count; ++k) bin_fragment(tiny.fragment[k]);
      }
      return p != Preparation::General;
    };
    if (separate != nullptr) {
      // The vertices kSeparateTrianglesAtATime triangles at a time, into the thread's own
      // arrays; each triangle names its corners there.
      thread_local std::vector<VertexCodes> batch_codes;
      thread_local std::vector<WindowVertex> batch_window;
      batch_codes.resize(3 * kSeparateTrianglesAtATime);
      batch_window.resize(3 * kSeparateTrianglesAtATime);
      for (std::size_t b0 = begin; b0 < end && !needs_clipping.load();) {
        const std::size_t b1 = std::min(end, b0 + kSeparateTrianglesAtATime);
        separate->make(3 * b0, 3 * b1, batch_codes.data(), batch_window.data());
        const std::size_t made = 3 * (b1 - b0);
        counting.window_vertices = std::span<const WindowVertex>(batch_window.data(), made);
        const std::span<const VertexCodes> batch(batch_codes.data(), made);
        for (std::size_t i = b0; i < b1 && !needs_clipping.load(); i += kTinyBatch) {
          // kTinyBatch triangles in lanes where the draw allows (tiny_triangles.hpp), the
          // rest of them one at a time.
          const std::size_t n = std::min(kTinyBatch, b1 - i);
          const auto first = static_cast<std::uint32_t>(3 * (i - b0));
          const auto triangle_at = [&](std::size_t j) {
            const auto v = static_cast<std::uint32_t>(first + 3 * j);
            return assembly::Primitive{{v, v + 1, v + 2}, v + 2, 3, 0b111};
          };
          if (tiny_lanes) {
            for (std::size_t j = 0; j < n; ++j) corners.set(j, triangle_at(j));
            settle_in_lanes(batch, corners, n);
          }
          for_each_left(tiny_lanes, n, [&](std::size_t j) {
            if (tiny_lanes && bin_settled(j)) return true;
            const assembly::Primitive triangle = triangle_at(j);
            make_room(1);
            PreparedTriangle& record = (*chunk_records)[prepared];
            const Preparation p = prepare_triangle(counting, {}, batch, triangle, record, &tiny);
            if (bin_prepared(p, record)) return true;
            needs_clipping.store(true);
            return false;
          });
        }
        b0 = b1;
      }
      return;
    }
    // The primitives assembled kTinyBatch at a time, this batch's and the next one's (for
    // the prefetch below), each batch's vertex ids checked before anything reads through
    // them: an id beyond the vertices stops the draw before pass 2 (draw() throws).
    // An indexed GL_TRIANGLES draw's batches go from the indices straight into the lanes'
    // corners (triangle i: elements 3i, 3i + 1, 3i + 2, provoked by the last, as
    // assemble_primitive_range makes it), its Primitive made only for the scalar path
    // (assemble_primitive_range alone was 2% of the bunny's one-thread frame and 4% of the
    // 1M sphere's, perf).
    const bool direct_corners =
        source->type == PrimitiveType::Triangles && !source->indices.empty();
    assembly::Primitive batches[2][kTinyBatch];
    TinyCorners corner_batches[2];
    const auto assemble_batch = [&](std::size_t i0, std::size_t b) {
      const std::size_t last = std::min(end, i0 + kTinyBatch);
      std::uint32_t largest = 0;
      if (direct_corners) {
        TinyCorners& out = corner_batches[b];
        const std::uint32_t* element = source->indices.data() + 3 * i0;
        for (std::size_t j = 0; j < last - i0; ++j, element += 3) {
          for (int k = 0; k < 3; ++k) out.corner[k][j] = element[k];
          out.provoking[j] = element[2];
          largest = std::max({largest, element[0], element[1], element[2]});
        }
      } else {
        largest = source->assemble(i0, last, batches[b]);
      }
      if (largest < vertex_limit) return true;
      bad_index.store(true);
      return false;
    };
    const auto primitive_at = [&](std::size_t b, std::size_t j) -> assembly::Primitive {
      if (!direct_corners) return batches[b][j];
      const TinyCorners& c = corner_batches[b];
      return {{c.corner[0][j], c.corner[1][j], c.corner[2][j]}, c.provoking[j], 3, 0b111};
    };
    if (!assemble_batch(begin, 0)) return;
    std::size_t lanes_resume = begin;  // kSkipLanesAfterScalarBatch
    for (std::size_t i0 = begin, b = 0; i0 < end; i0 += kTinyBatch, b ^= 1) {
      const std::size_t n = std::min(kTinyBatch, end - i0);
      const std::size_t next_n = std::min(kTinyBatch, end - (i0 + n));
      if (next_n > 0 && !assemble_batch(i0 + n, b ^ 1)) break;
      const bool in_lanes = tiny_lanes && i0 >= lanes_resume;
      if (in_lanes) {
        if (!direct_corners) {
          for (std::size_t j = 0; j < n; ++j) corner_batches[b].set(j, batches[b][j]);
        }
        // The next batch's window vertices, fetched while this one is settled: in a mesh's
        // order they miss the cache, and the lanes' gathers wait for them (prefetching
        // their codes too measured no better).
        for (std::size_t j = 0; j < next_n; ++j) {
          for (const std::uint32_t v : primitive_at(b ^ 1, j).v) {
            __builtin_prefetch(&ctx.window_vertices[v]);
          }
        }
        settle_in_lanes(codes, corner_batches[b], n);
        std::size_t scalar = 0;
        for (std::size_t j = 0; j < n; ++j) scalar += lanes.outcome[j] == TinyOutcome::Scalar;
        if (2 * scalar > n) lanes_resume = i0 + kSkipLanesAfterScalarBatch;
      }
      for_each_left(in_lanes, n, [&](std::size_t j) {
        if (in_lanes && bin_settled(j)) return true;
        const std::size_t i = i0 + j;
        const assembly::Primitive primitive = primitive_at(b, j);
        if (chunk_records != nullptr && primitive.count == 3) {
          make_room(1);
          PreparedTriangle& record = (*chunk_records)[prepared];
          const Preparation p =
              prepare_triangle(counting, vertices, codes, primitive, record, &tiny);
          if (p == Preparation::Finished) return true;
          if (bin_prepared(p, record)) return true;
        }
        const TileRange r = tiles_of(ctx, grid, codes, primitive);
        if (r.skipped) return true;
        if (r.rejected) {
          ++chunk_stats[chunk].primitives_trivially_rejected;  // as the serial loop counts it
          return true;
        }
        owner[i] = static_cast<std::uint32_t>(r.ty0 * grid.columns + r.tx0);
        bins.add(chunk, r, static_cast<std::uint32_t>(i));
        return true;
      });
    }
  });

  if (time_passes) {  // each run of kChunkPrimitives' time, for the next draw's layout
    unit_times.assign(units_of(primitive_count), 0.0f);
    for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
      unit_times[chunk_starts[chunk] / kChunkPrimitives] += chunk_times[chunk];
    }
  }
  if (needs_clipping.load()) return false;  // nothing drawn, nothing counted
  if (bad_index.load()) {                   // nothing drawn: the error names the first bad index
    assembly::check_indices(source->indices, 0, source->indices.size(), vertex_limit);
  }

  // Pass 2: the tiles, each with a context of its own (counters, scratch) writing only its
  // pixels; per-primitive counts go to the owner tile's counters, the rest are dropped.
  std::vector<DrawStats> tile_stats(tiles);
  // A deferred clear of the target (Framebuffer::has_pending_clear) is written by each tile
  // as it starts, into the cache the tile's primitives then find it in, when the tiles cover
  // the target; else now, before any thread reads the target.
  // A tile that no primitive touches writes the colour of the clear but leaves its depth
  // clear pending (Framebuffer::defer_depth_clear), as does one whose depth clear an
  // earlier draw left pending: depth_tiles marks the tiles whose depth is to be cleared to
  // depth_value, in and out (kept by the thread: it trades memory with the framebuffer).
  PendingClear clear;
  thread_local std::vector<std::uint8_t> kept_depth_tiles;
  std::vector<std::uint8_t>& depth_tiles = kept_depth_tiles;
  depth_tiles.clear();
  float depth_value = 1.0f;
  const bool whole_target = grid.area == PixelRect{0, 0, ctx.target.width(), ctx.target.height()};
  if (whole_target) {
    clear = ctx.target.take_pending_clear();
    if (clear.depth) {
      depth_tiles.assign(tiles, 1);
      depth_value = clear.depth_value;
      clear.depth = false;
    } else {
      ctx.target.take_deferred_depth_tiles({kTileWidth, kTileHeight}, &depth_value, depth_tiles);
    }
  } else {
    ctx.target.resolve_pending_clear();
  }
  thread_local WorkLists kept_tile_lists;
  WorkLists& tile_lists = kept_tile_lists;
  // Each tile's time in this draw, for the next one's runs (kept by the calling thread; the
  // tiles' threads write their own tiles'), on two threads or more.
  thread_local std::vector<float> kept_tile_times;
  std::vector<float>& tile_times = kept_tile_times;
  order_tiles(bins, tile_times, chunk_lists, pass_threads(threads), tile_lists);
  tile_times.resize(tiles);
  parallel_for_lists(tile_lists, threads, [&](std::size_t tile) {
    const TileTimer timer(time_passes ? &tile_times[tile] : nullptr);
    DrawStats not_counted;
    DrawContext t(ctx.state, ctx.target, tile_stats[tile]);
    const ThreadScratch scratch(t);
    static_cast<DrawConstants&>(t) = ctx;  // everything the draw decided, then the tile
    t.tile_rect = grid.tile(static_cast<int>(tile));
    // The colour of the clear, and the depth where a primitive may need it, in one pass.
    PendingClear tile_clear = clear;
    const bool touched = bins.touched(tile);
    if (touched && !depth_tiles.empty() && depth_tiles[tile] != 0) {
      tile_clear.depth = true;
      tile_clear.depth_value = depth_value;
      depth_tiles[tile] = 0;
    }
    if (tile_clear.any()) ctx.target.apply_clear(tile_clear, t.tile_rect);
    if (!touched) return;  // nothing to draw; a pending depth stays pending
    // Phong pixels are lit a vector at a time across the tile's triangles; whatever else
    // writes the tile's colours flushes them first (DrawContext::phong_queue).
    t.keep_phong_queue = true;
    for (std::size_t chunk = 0; chunk < chunks; ++chunk) {
      const std::vector<std::uint32_t>& bin = bins.bin(chunk, tile);
      // The entries before `asked_far` have had their records asked for into the second-level
      // cache (prefetch_prepared_triangle).
      std::size_t asked_far = 0;
      // The run of entries of `kind` from bin[k] (at most kRecordRun) into run[0..], their
      // records (of `made`) asked for into the first-level cache; returns its length.
      const auto collect_run = [&](std::size_t k, EntryKind kind, const auto& made, auto* run) {
        std::size_t n = 0;
        for (; n < kRecordRun && k + n < bin.size() && kind_of(bin[k + n]) == kind; ++n) {
          run[n] = &made[index_of(bin[k + n])];
          prefetch_prepared_triangle(*run[n]);
        }
        return n;
      };
      for (std::size_t k = 0; k < bin.size(); ++k) {
        const std::uint32_t entry = bin[k];
        for (const std::size_t end = std::min(k + kFarAhead, bin.size()); asked_far < end;
             ++asked_far) {
          const std::uint32_t ahead = bin[asked_far];
          if ((ahead & kRecordBit) == 0) continue;  // a fragment or a primitive
          if (ahead & kFragmentBit) {
            prefetch_prepared_triangle<2>(compact[chunk][index_of(ahead)]);
          } else {
            prefetch_prepared_triangle<2>(records[chunk][index_of(ahead)]);
          }
        }
        // A bit test a kind, as before there were compact records: tiny_1m's tiles take a
        // million fragment entries a frame.
        if ((entry & kCompactBits) == kCompactBits) {
          // The run of compact entries from here, in one call.
          const CompactTriangle* run[kRecordRun];
          const std::size_t n = collect_run(k, EntryKind::Compact, compact[chunk], run);
          draw_compact_triangles(t, run, n);
          k += n - 1;
          continue;
        }
        if (entry & kRecordBit) {
          // The run of record entries from here: its small triangles in one call each stretch.
          const PreparedTriangle* run[kRecordRun];
          const std::size_t n = collect_run(k, EntryKind::Record, records[chunk], run);
          for (std::size_t drawn = 0; drawn < n;) {
            drawn += draw_prepared_small_triangles(t, run + drawn, n - drawn);
            if (drawn < n) draw_prepared_triangle(t, *run[drawn++]);
          }
          k += n - 1;
          continue;
        }
        if (entry & kFragmentBit) {
          // The run of fragment entries from here, in bin order.
          std::size_t run = 1;
          while (k + run < bin.size() && kind_of(bin[k + run]) == EntryKind::Fragment) ++run;
          const std::vector<PreparedFragment>& made = fragments[chunk];
          if (phong_fragments) {  // queued with the records' Phong pixels, in bin order
            draw_phong_fragment_run(t, bin.data() + k, run, made, phong_values[chunk]);
          } else {
            draw_prepared_fragments(t, run, [&](std::size_t j) -> const PreparedFragment& {
              return made[bin[k + j] & ~kFragmentBit];
            });
          }
          k += run - 1;
          continue;
        }
        flush_phong_queue(t);  // the general path may write colours directly
        t.primitive_stats = owner[entry] == tile ? &tile_stats[tile] : &not_counted;
        dispatch(t, vertices, codes, source->at(entry));
      }
    }
    flush_phong_queue(t);
  });

  if (!depth_tiles.empty()) {
    ctx.target.defer_depth_clear({kTileWidth, kTileHeight}, depth_value, depth_tiles);
  }
  for (const DrawStats& s : chunk_stats) ctx.stats += s;
  for (const DrawStats& s : tile_stats) ctx.stats += s;
  return true;
}

}  // namespace

void draw_primitives_tiled(DrawContext& ctx, std::span<const ClipVertex> vertices,
                           std::span<const VertexCodes> codes,
                           const assembly::PrimitiveSource& primitives, std::size_t vertex_limit,
                           int threads) {
  draw_tiled(ctx, vertices, codes, &primitives, vertex_limit, nullptr, threads);
}

bool draw_separate_triangles_tiled(DrawContext& ctx, const SeparateTriangles& triangles,
                                   int threads) {
  return draw_tiled(ctx, {}, {}, nullptr, 0, &triangles, threads);
}

}  // namespace softgl::pipeline
