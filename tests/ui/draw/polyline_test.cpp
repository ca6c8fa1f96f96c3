#include <gtest/gtest.h>

#include "ui/draw/draw_list.hpp"

namespace es::ui {
namespace {

// A path sampled far finer than the pixels it covers: 1001 points 0.01 px apart in a 100 x 100
// pixel layer. Points under a pixel from the last one kept are left out, the end stays.
TEST(Polyline, LeavesOutSubPixelStepsAndKeepsTheEnd) {
  std::vector<Eigen::Vector2f> path;
  for (int i = 0; i <= 1000; ++i) path.emplace_back(0.01f * static_cast<float>(i), 50.0f);
  DrawList dl;
  dl.begin_overlay(Rect{0, 0, 100, 100});
  dl.polyline(path, colors::kBlack, 1.0f);
  const auto& lines = dl.layers().back().lines;
  ASSERT_EQ(lines.size() % 2, 0u);
  EXPECT_EQ(lines.size() / 2, 10u);  // 10 px long, steps of one pixel
  EXPECT_FLOAT_EQ(lines.front().x, 0.0f);
  EXPECT_FLOAT_EQ(lines.back().x, 10.0f);
  for (std::size_t k = 1; k + 1 < lines.size(); k += 2) EXPECT_EQ(lines[k].x, lines[k + 1].x);  // joined
}

// A layer whose pixel size is unknown (no viewport) draws every segment, as does a path whose
// steps are all longer than a pixel.
TEST(Polyline, KeepsEverySegmentWithoutAViewportOrAboveAPixel) {
  std::vector<Eigen::Vector3f> fine, coarse;
  for (int i = 0; i <= 100; ++i) fine.emplace_back(0.001f * static_cast<float>(i), 0.0f, 0.0f);
  for (int i = 0; i <= 20; ++i) coarse.emplace_back(2.0f * static_cast<float>(i), 10.0f, 0.0f);
  DrawList dl;
  dl.begin_layer(Eigen::Matrix4f::Identity());
  dl.polyline(fine, colors::kBlack, 1.0f);
  EXPECT_EQ(dl.layers().back().lines.size(), 200u);
  dl.begin_overlay(Rect{0, 0, 100, 100});
  dl.polyline(coarse, colors::kBlack, 1.0f);
  EXPECT_EQ(dl.layers().back().lines.size(), 40u);
}

}  // namespace
}  // namespace es::ui
