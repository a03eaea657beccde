// Primitive assembly: vertex order, strip winding and provoking vertices of the ten modes.
#include <gtest/gtest.h>

#include "assembly/assembly.hpp"

namespace softgl::assembly {
namespace {

struct Expected {
  std::vector<std::uint32_t> v;
  std::uint32_t provoking;
};

void expect_primitives(PrimitiveType type, std::size_t n, const std::vector<Expected>& expected,
                       std::span<const std::uint32_t> indices = {}) {
  std::vector<Primitive> out;
  assemble_primitives(type, n, indices, out);
  ASSERT_EQ(out.size(), expected.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    ASSERT_EQ(out[i].count, expected[i].v.size()) << i;
    for (std::size_t k = 0; k < expected[i].v.size(); ++k)
      EXPECT_EQ(out[i].v[k], expected[i].v[k]) << i;
    EXPECT_EQ(out[i].provoking, expected[i].provoking) << i;
  }
}

TEST(Assembly, PointsAndLines) {
  expect_primitives(PrimitiveType::Points, 3, {{{0}, 0}, {{1}, 1}, {{2}, 2}});
  expect_primitives(PrimitiveType::Lines, 5, {{{0, 1}, 1}, {{2, 3}, 3}});  // the 5th is dropped
  expect_primitives(PrimitiveType::LineStrip, 4, {{{0, 1}, 1}, {{1, 2}, 2}, {{2, 3}, 3}});
  expect_primitives(PrimitiveType::LineLoop, 3, {{{0, 1}, 1}, {{1, 2}, 2}, {{2, 0}, 0}});
  expect_primitives(PrimitiveType::LineStrip, 1, {});
}

TEST(Assembly, TrianglesStripsAndFans) {
  expect_primitives(PrimitiveType::Triangles, 7, {{{0, 1, 2}, 2}, {{3, 4, 5}, 5}});
  // Odd strip triangles swap their first two vertices to keep the first one's winding.
  expect_primitives(PrimitiveType::TriangleStrip, 5,
                    {{{0, 1, 2}, 2}, {{2, 1, 3}, 3}, {{2, 3, 4}, 4}});
  expect_primitives(PrimitiveType::TriangleFan, 5,
                    {{{0, 1, 2}, 2}, {{0, 2, 3}, 3}, {{0, 3, 4}, 4}});
  expect_primitives(PrimitiveType::TriangleStrip, 2, {});
}

TEST(Assembly, QuadsSplitAlongTheV0V2Diagonal) {
  expect_primitives(PrimitiveType::Quads, 9,
                    {{{0, 1, 2}, 3}, {{0, 2, 3}, 3}, {{4, 5, 6}, 7}, {{4, 6, 7}, 7}});
  // Quad strip: quad i has corners 2i, 2i+1, 2i+3, 2i+2 and is provoked by 2i+3.
  expect_primitives(PrimitiveType::QuadStrip, 6,
                    {{{0, 1, 3}, 3}, {{0, 3, 2}, 3}, {{2, 3, 5}, 5}, {{2, 5, 4}, 5}});
}

TEST(Assembly, QuadsOfADrawThatNeedsClippingSplitAlongV1V3) {
  std::vector<Primitive> out;
  assemble_primitives(PrimitiveType::Quads, 8, {}, out, QuadSplit::AlongV1V3);
  ASSERT_EQ(out.size(), 4u);
  const std::uint32_t expected[4][3] = {{0, 1, 3}, {1, 2, 3}, {4, 5, 7}, {5, 6, 7}};
  for (std::size_t i = 0; i < 4; ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(out[i].v[k], expected[i][k]) << i;
    EXPECT_EQ(out[i].provoking, i < 2 ? 3u : 7u) << i;  // the quad's last vertex provokes
  }
  // The outline is v0 v1 v2 v3: (v0 v1 v3) keeps v0->v1 and v3->v0, (v1 v2 v3) keeps v1->v2
  // and v2->v3; v1-v3 is in neither outline.
  EXPECT_EQ(out[0].boundary_edges, 0b101);
  EXPECT_EQ(out[1].boundary_edges, 0b011);
}

TEST(Assembly, PolygonIsAFanProvokedByItsFirstVertex) {
  expect_primitives(PrimitiveType::Polygon, 5, {{{0, 1, 2}, 0}, {{0, 2, 3}, 0}, {{0, 3, 4}, 0}});
  expect_primitives(PrimitiveType::Polygon, 2, {});
}

TEST(Assembly, IndicesMapElementsToVertices) {
  const std::uint32_t indices[] = {7, 3, 9, 4};
  expect_primitives(PrimitiveType::TriangleStrip, 4, {{{7, 3, 9}, 9}, {{9, 3, 4}, 4}}, indices);
  expect_primitives(PrimitiveType::LineLoop, 4,
                    {{{7, 3}, 3}, {{3, 9}, 9}, {{9, 4}, 4}, {{4, 7}, 7}}, indices);
}

TEST(Assembly, AnyRangeOfPrimitivesIsWhatTheWholeDrawMakes) {
  // Threads assemble parts of a draw (assemble_primitive_range): each part must be exactly
  // the primitives the whole draw has there, for every mode, size and cut.
  const std::uint32_t indices[] = {5, 0, 9, 2, 8, 1, 7, 3, 6, 4, 11, 10, 12};
  for (int t = 0; t <= static_cast<int>(PrimitiveType::Polygon); ++t) {
    const auto type = static_cast<PrimitiveType>(t);
    for (std::size_t n = 0; n <= std::size(indices); ++n) {
      for (const QuadSplit split : {QuadSplit::AlongV0V2, QuadSplit::AlongV1V3}) {
        std::vector<Primitive> whole;
        assemble_primitives(type, n, std::span(indices, n), whole, split);
        ASSERT_EQ(whole.size(), primitive_count(type, n)) << t << " " << n;
        for (std::size_t cut = 0; cut <= whole.size(); ++cut) {
          std::vector<Primitive> parts(whole.size());
          assemble_primitive_range(type, n, std::span(indices, n), 0, cut, parts.data(), split);
          assemble_primitive_range(type, n, std::span(indices, n), cut, whole.size(),
                                   parts.data() + cut, split);
          for (std::size_t i = 0; i < whole.size(); ++i) {
            SCOPED_TRACE(testing::Message() << "mode " << t << ", " << n << " elements, cut " << cut
                                            << ", primitive " << i);
            EXPECT_EQ(parts[i].count, whole[i].count);
            for (int k = 0; k < 3; ++k) EXPECT_EQ(parts[i].v[k], whole[i].v[k]);
            EXPECT_EQ(parts[i].provoking, whole[i].provoking);
            EXPECT_EQ(parts[i].boundary_edges, whole[i].boundary_edges);
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace softgl::assembly
