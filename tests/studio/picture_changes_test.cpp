// Which pixels of a picture differ from the one before (ui/studio/picture_changes.hpp): every
// differing pixel inside the rectangles, at most as many rectangles as asked, and apart where
// the changes lie apart.
#include "ui/studio/picture_changes.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

using es::studio::changed_pixels;
using es::studio::changes_over_both;
using es::studio::PictureChanges;
using es::studio::PixelRect;
using es::ui::BgraImage;

namespace {

BgraImage picture(int w, int h, std::uint32_t seed) {
  BgraImage im{w, h, std::vector<std::uint8_t>(std::size_t{4} * static_cast<std::size_t>(w) * h)};
  std::mt19937 rng(seed);
  for (auto& b : im.bgra) b = static_cast<std::uint8_t>(rng());
  return im;
}

// Changes one byte of pixel (x, y): a single channel, as antialiasing of a moved edge does.
void touch(BgraImage& im, int x, int y, int channel = 1) {
  im.bgra[std::size_t{4} * (static_cast<std::size_t>(y) * im.width + x) + channel] ^= 0x01;
}

bool inside(const std::vector<PixelRect>& rects, int x, int y) {
  for (const PixelRect& r : rects) {
    if (r.contains(x, y)) return true;
  }
  return false;
}

// Every pixel of `after` unlike `before` lies in a rectangle of `c`; each rectangle is inside
// the picture and not empty.
void expect_covers(const BgraImage& before, const BgraImage& after, const PictureChanges& c) {
  ASSERT_FALSE(c.every_pixel);
  for (const PixelRect& r : c.rects) {
    EXPECT_FALSE(r.empty());
    EXPECT_GE(r.x0, 0);
    EXPECT_GE(r.y0, 0);
    EXPECT_LE(r.x1, after.width);
    EXPECT_LE(r.y1, after.height);
  }
  long missed = 0;
  for (int y = 0; y < after.height; ++y) {
    for (int x = 0; x < after.width; ++x) {
      const std::size_t at = std::size_t{4} * (static_cast<std::size_t>(y) * after.width + x);
      const bool differs = before.bgra[at] != after.bgra[at] || before.bgra[at + 1] != after.bgra[at + 1] ||
                           before.bgra[at + 2] != after.bgra[at + 2] || before.bgra[at + 3] != after.bgra[at + 3];
      missed += differs && !inside(c.rects, x, y);
    }
  }
  EXPECT_EQ(missed, 0) << "differing pixels outside every rectangle";
}

}  // namespace

TEST(PictureChanges, TheSamePictureChangesNothingAndANewSizeChangesEveryPixel) {
  const BgraImage a = picture(534, 369, 1);
  EXPECT_TRUE(changed_pixels(a, a).none());
  EXPECT_TRUE(changed_pixels(a, picture(533, 369, 1)).every_pixel);
  EXPECT_TRUE(changed_pixels(BgraImage{}, a).every_pixel);  // a canvas's first picture
}

TEST(PictureChanges, OnePixelIsOneRectangleOfOnePixelWhereverItIs) {
  const BgraImage a = picture(534, 369, 2);
  for (const auto& [x, y] : {std::pair{0, 0}, {533, 368}, {31, 15}, {32, 16}, {300, 200}}) {
    BgraImage b = a;
    touch(b, x, y, (x + y) % 4);
    const PictureChanges c = changed_pixels(a, b);
    ASSERT_EQ(c.rects.size(), 1u);
    EXPECT_EQ(c.rects[0], (PixelRect{x, y, x + 1, y + 1}));
  }
}

// The replay's arm on the left and a label on the right, in the same rows: two rectangles, not
// the strip between them (115000 pixels, more than a copy is worth: copy_rects.hpp); two pieces
// close together are one (a copy spared for the 300 pixels between them).
TEST(PictureChanges, ChangesApartStayApartAndChangesCloseTogetherAreOne) {
  const BgraImage a = picture(534, 369, 3);
  BgraImage b = a;
  for (int y = 20; y < 300; ++y) {
    for (int x = 40; x < 70; ++x) touch(b, x, y);
    for (int x = 480; x < 500; ++x) touch(b, x, y);
  }
  const PictureChanges apart = changed_pixels(a, b);
  expect_covers(a, b, apart);
  ASSERT_EQ(apart.rects.size(), 2u);
  std::int64_t area = 0;
  for (const PixelRect& r : apart.rects) area += r.area();
  EXPECT_EQ(area, 280 * 30 + 280 * 20);
  BgraImage c = a;
  for (int x = 200; x < 210; ++x) {
    for (int y = 100; y < 110; ++y) touch(c, x, y);
    for (int y = 140; y < 150; ++y) touch(c, x, y);
  }
  const PictureChanges close = changed_pixels(a, c);
  expect_covers(a, c, close);
  ASSERT_EQ(close.rects.size(), 1u);
  EXPECT_EQ(close.rects[0], (PixelRect{200, 100, 210, 150}));
}

// Scattered changes everywhere (more runs than are merged one by one): still every pixel
// covered, in at most the rectangles asked for.
TEST(PictureChanges, ManyScatteredChangesAreCoveredInAtMostTheRectanglesAskedFor) {
  std::mt19937 rng(4);
  for (const std::size_t max_rects : {std::size_t{1}, std::size_t{2}, std::size_t{4}, std::size_t{9}}) {
    const BgraImage a = picture(649, 225, 5);
    BgraImage b = a;
    for (int k = 0; k < 900; ++k) touch(b, static_cast<int>(rng() % 649), static_cast<int>(rng() % 225), k % 4);
    const PictureChanges c = changed_pixels(a, b, max_rects);
    expect_covers(a, b, c);
    EXPECT_LE(c.rects.size(), max_rects);
    EXPECT_GE(c.rects.size(), 1u);
  }
}

TEST(PictureChanges, OverTwoStepsTheUnionOfBothIsCoveredAndANewSizeIsEveryPixel) {
  const BgraImage a = picture(300, 200, 6);
  BgraImage b = a, c = a;
  touch(b, 10, 10);
  c = b;
  touch(c, 250, 150);
  touch(c, 120, 20);
  const PictureChanges both = changes_over_both(changed_pixels(a, b), changed_pixels(b, c));
  expect_covers(a, c, both);
  EXPECT_LE(both.rects.size(), es::studio::kMaxPictureChanges);
  EXPECT_TRUE(changes_over_both(PictureChanges{}, changed_pixels(b, c)).every_pixel);
  EXPECT_TRUE(changes_over_both(changed_pixels(a, b), PictureChanges{}).every_pixel);
  EXPECT_TRUE(changes_over_both(changed_pixels(a, a), changed_pixels(a, a)).none());
}
