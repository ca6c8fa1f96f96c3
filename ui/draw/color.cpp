#include "ui/draw/color.hpp"

#include <array>
#include <cmath>

namespace es::ui {

Color series_color(int index) {
  static constexpr std::array<std::uint32_t, 10> tab10 = {0x1f77b4, 0xd62728, 0x2ca02c, 0xff7f0e, 0x9467bd,
                                                          0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};
  return Color::rgb(tab10[static_cast<std::size_t>(((index % 10) + 10) % 10)]);
}

Color viridis(double t) {
  // Control points of matplotlib's viridis at t = 0, 1/8, ..., 1, linearly interpolated.
  static constexpr std::array<std::array<float, 3>, 9> k = {{{0.267f, 0.005f, 0.329f},
                                                             {0.283f, 0.141f, 0.458f},
                                                             {0.254f, 0.265f, 0.530f},
                                                             {0.207f, 0.372f, 0.553f},
                                                             {0.164f, 0.471f, 0.558f},
                                                             {0.128f, 0.567f, 0.551f},
                                                             {0.135f, 0.659f, 0.518f},
                                                             {0.478f, 0.821f, 0.318f},
                                                             {0.993f, 0.906f, 0.144f}}};
  const double x = std::clamp(t, 0.0, 1.0) * 8.0;
  const int i = std::min(7, static_cast<int>(std::floor(x)));
  const float f = static_cast<float>(x - i);
  const auto& a = k[static_cast<std::size_t>(i)];
  const auto& b = k[static_cast<std::size_t>(i + 1)];
  return Color::from_float(a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]));
}

}  // namespace es::ui
