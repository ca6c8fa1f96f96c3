// The present's rectangles (ui/studio/copy_rects.hpp): a frame's damage with the rectangles merged
// where one copy of their union is cheaper than two, and never a pixel of the damage left out.
#include "ui/studio/copy_rects.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

using es::studio::PixelRect;
using es::studio::rects_to_copy;

namespace {

bool covers(const std::vector<PixelRect>& rects, int x, int y) {
  for (const PixelRect& r : rects) {
    if (r.contains(x, y)) return true;
  }
  return false;
}

// An idle table tennis frame's damage, as the window reported it: the scene's new picture, the
// samples table's reward and outcome columns, two value fields and the status line.
TEST(CopyRects, AFramesSmallNeighboursShareACopyAndItsPictureKeepsItsOwn) {
  const std::vector<PixelRect> damage{{301, 54, 837, 425},  {1005, 509, 1043, 712}, {1103, 509, 1187, 712},
                                      {222, 431, 233, 444}, {74, 362, 165, 395},    {7, 160, 274, 174}};
  const std::vector<PixelRect> copies = rects_to_copy(damage);
  EXPECT_LT(copies.size(), damage.size());
  EXPECT_GE(copies.size(), 2u);
  // The table's two columns, 60 pixels apart, are one copy; the picture is copied alone.
  EXPECT_TRUE(std::find(copies.begin(), copies.end(), PixelRect{1005, 509, 1187, 712}) != copies.end());
  EXPECT_TRUE(std::find(copies.begin(), copies.end(), PixelRect{301, 54, 837, 425}) != copies.end());
}

TEST(CopyRects, FarApartRectanglesStayApartAndOverlappingOnesMerge) {
  EXPECT_EQ(rects_to_copy({{0, 0, 10, 10}, {1000, 600, 1010, 610}}, 45000).size(), 2u);  // 616000 added
  EXPECT_EQ(rects_to_copy({{0, 0, 10, 10}, {50, 0, 60, 10}}, 45000), (std::vector<PixelRect>{{0, 0, 60, 10}}));
  EXPECT_EQ(rects_to_copy({{0, 0, 10, 10}, {50, 0, 60, 10}}, 399).size(), 2u);  // 400 added
}

TEST(CopyRects, NothingIsMergedWithoutAPixelBudgetButOverlapsAndEmptyOnesGo) {
  EXPECT_EQ(rects_to_copy({{0, 0, 100, 10}, {0, 100, 100, 110}}, 0).size(), 2u);
  // Overlapping by half: the union adds no pixel over the two, so it is one copy.
  EXPECT_EQ(rects_to_copy({{0, 0, 100, 10}, {0, 5, 100, 15}}, 0), (std::vector<PixelRect>{{0, 0, 100, 15}}));
  EXPECT_TRUE(rects_to_copy({{5, 5, 5, 9}, {3, 3, 2, 8}}).empty());
  EXPECT_TRUE(rects_to_copy({}).empty());
}

// Random damage: every pixel of it is copied, no copy is empty, there are never more copies than
// rectangles, and the pixels copied grow by at most one budget per copy saved.
TEST(CopyRects, RandomDamageIsCopiedWholeWithinTheBudget) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(0, 199), size(0, 60), count(0, 6);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<PixelRect> damage;
    for (int k = count(rng); k > 0; --k) {
      const int x = coord(rng), y = coord(rng);
      damage.push_back({x, y, x + size(rng), y + size(rng)});
    }
    const std::int64_t budget = trial % 3 == 0 ? 0 : 2000;
    const std::vector<PixelRect> copies = rects_to_copy(damage, budget);
    int nonempty = 0;
    for (const PixelRect& r : damage) nonempty += r.empty() ? 0 : 1;
    ASSERT_LE(copies.size(), static_cast<std::size_t>(nonempty)) << "trial " << trial;
    std::int64_t damaged = 0, copied = 0;  // pixels each copy handles, summed (overlaps twice)
    for (const PixelRect& r : damage) damaged += r.area();
    for (const PixelRect& c : copies) {
      ASSERT_FALSE(c.empty()) << "trial " << trial;
      copied += c.area();
    }
    for (int y = 0; y < 260; ++y) {
      for (int x = 0; x < 260; ++x) {
        ASSERT_TRUE(!covers(damage, x, y) || covers(copies, x, y)) << "trial " << trial << ": pixel " << x << "," << y;
      }
    }
    const std::int64_t merges = nonempty - static_cast<std::int64_t>(copies.size());
    EXPECT_LE(copied - damaged, merges * budget) << "trial " << trial;
  }
}

}  // namespace
