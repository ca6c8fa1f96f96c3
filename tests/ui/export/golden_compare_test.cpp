// The comparison itself: a deliberately altered image must fail, noise within the tolerance
// must pass, and a failure must leave the candidate and a diff image behind.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/ui/golden.hpp"
#include "ui/export/png.hpp"

namespace es::ui {
namespace {

Image golden(const std::string& name) {
  return read_png(std::filesystem::path(ES_GOLDEN_DIR) / (name + ".png"));
}

TEST(GoldenCompare, DeliberatelyAlteredImageFails) {
  if (testing::updating_goldens()) GTEST_SKIP() << "goldens are being regenerated";
  Image img = golden("reacher_final_arms");
  // Paint a 40 x 40 block (0.17 % of the pixels) red: over the 0.1 % allowance.
  for (int y = 300; y < 340; ++y) {
    for (int x = 600; x < 640; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = 255, p[1] = 0, p[2] = 0;
    }
  }
  const std::string msg = testing::check_golden("reacher_final_arms", img);
  EXPECT_FALSE(msg.empty());
  EXPECT_NE(msg.find("differ"), std::string::npos) << msg;
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(ES_TEST_OUTPUT_DIR) / "reacher_final_arms.diff.png"));
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(ES_TEST_OUTPUT_DIR) / "reacher_final_arms.candidate.png"));
}

TEST(GoldenCompare, SmallNoiseWithinToleranceAndShiftOutside) {
  const Image a = golden("primitives");
  Image noisy = a;
  for (std::size_t i = 0; i < noisy.rgba.size(); i += 7)
    noisy.rgba[i] = static_cast<std::uint8_t>(std::min(255, noisy.rgba[i] + 4));
  EXPECT_TRUE(testing::compare_images(a, noisy, {}).passes({}));
  Image shifted = a;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 1; x < a.width; ++x) std::copy_n(a.pixel(x - 1, y), 4, shifted.pixel(x, y));
  }
  EXPECT_FALSE(testing::compare_images(a, shifted, {}).passes({}));
  Image smaller = a;
  smaller.width -= 1;
  EXPECT_FALSE(testing::compare_images(a, smaller, {}).passes({}));
}

TEST(GoldenCompare, MissingGoldenFailsAndWritesCandidate) {
  if (testing::updating_goldens()) GTEST_SKIP() << "goldens are being regenerated";
  const std::string msg = testing::check_golden("no_such_golden", golden("primitives"));
  EXPECT_NE(msg.find("no golden"), std::string::npos) << msg;
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(ES_TEST_OUTPUT_DIR) / "no_such_golden.candidate.png"));
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(ES_GOLDEN_DIR) / "no_such_golden.png"));
}

}  // namespace
}  // namespace es::ui
