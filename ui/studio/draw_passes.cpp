#include "ui/studio/draw_passes.hpp"

#include <algorithm>
#include <cmath>

namespace es::studio {

namespace {

bool whole_pixels(float v) {
  return std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e6f;
}

// The cover a command is if it is one opaque quad; else its rectangle is empty.
OpaqueCover covered(const ImDrawList& list, const ImDrawCmd& cmd) {
  if (cmd.UserCallback || cmd.ElemCount != 6) return {};
  const ImVec4& clip = cmd.ClipRect;
  if (!whole_pixels(clip.x) || !whole_pixels(clip.y) || !whole_pixels(clip.z) || !whole_pixels(clip.w)) return {};
  ImVec2 v[6], uv[6];
  for (int k = 0; k < 6; ++k) {
    const ImDrawVert& d = list.VtxBuffer[cmd.VtxOffset + list.IdxBuffer[cmd.IdxOffset + k]];
    if ((d.col >> IM_COL32_A_SHIFT & 0xFF) != 0xFF || !std::isfinite(d.pos.x) || !std::isfinite(d.pos.y)) return {};
    v[k] = d.pos;
    uv[k] = d.uv;
  }
  float x0 = v[0].x, x1 = x0, y0 = v[0].y, y1 = y0;
  for (const ImVec2& p : v)
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  // Each triangle is three corners of the box, the fourth left out; the two cover the box only
  // when the corners they leave out are opposite (they then share the other diagonal).
  int left_out[2];
  for (int t = 0; t < 2; ++t) {
    int corners = 0;  // bit (x == x1) + 2 * (y == y1) of each vertex
    for (int k = 0; k < 3; ++k) {
      const ImVec2& p = v[3 * t + k];
      if ((p.x != x0 && p.x != x1) || (p.y != y0 && p.y != y1)) return {};
      corners |= 1 << ((p.x == x1 ? 1 : 0) + (p.y == y1 ? 2 : 0));
    }
    if (__builtin_popcount(corners) != 3) return {};  // degenerate
    left_out[t] = __builtin_ctz(~corners & 0xF);
  }
  if ((left_out[0] ^ left_out[1]) != 3) return {};
  OpaqueCover c;
  // Pixel i's centre i + 0.5 lies strictly inside [x0, x1] for ceil(x0) <= i < floor(x1): drawn
  // whatever the rasteriser's rule for centres on an edge.
  const auto px = [](float f) { return static_cast<int>(std::clamp(f, -1e6f, 1e6f)); };
  const PixelRect box{px(std::ceil(x0)), px(std::ceil(y0)), px(std::floor(x1)), px(std::floor(y1))};
  c.rect = box.intersected({px(clip.x), px(clip.y), px(clip.z), px(clip.w)});
  c.texture = cmd.TextureId;
  c.quad_min = ImVec2(x0, y0);
  c.quad_max = ImVec2(x1, y1);
  c.whole_texture = true;
  for (int k = 0; k < 6; ++k) {
    c.whole_texture =
        c.whole_texture && uv[k].x == (v[k].x == x1 ? 1.0f : 0.0f) && uv[k].y == (v[k].y == y1 ? 1.0f : 0.0f);
  }
  return c;
}

}  // namespace

bool OpaqueCover::one_texel_per_pixel(int width, int height) const {
  return whole_texture && whole_pixels(quad_min.x) && whole_pixels(quad_min.y) &&
         quad_max.x - quad_min.x == static_cast<float>(width) && quad_max.y - quad_min.y == static_cast<float>(height);
}

std::vector<OpaqueCover> find_covers(const ImDrawData& frame, const std::function<bool(ImTextureID)>& opaque) {
  std::vector<OpaqueCover> covers;
  std::size_t index = 0;
  for (int l = 0; l < frame.CmdListsCount; ++l) {
    const ImDrawList& list = *frame.CmdLists[l];
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
      if (cmd.TextureId && opaque(cmd.TextureId)) {
        OpaqueCover c = covered(list, cmd);
        c.command = index;
        if (!c.rect.empty()) covers.push_back(c);
      }
      ++index;
    }
  }
  return covers;
}

std::vector<PixelRect> without_overlaps(std::vector<PixelRect> rects) {
  std::erase_if(rects, [](const PixelRect& r) { return r.empty(); });
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < rects.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < rects.size() && !merged; ++j) {
        if (rects[i].intersected(rects[j]).empty()) continue;
        merge_pair(rects, {i, j, 0});
        merged = true;
      }
    }
  }
  return rects;
}

std::vector<DrawPass> plan_passes(const std::vector<PixelRect>& damage, const std::vector<OpaqueCover>& covers) {
  struct Piece {
    PixelRect rect;
    std::size_t limit;  // only the covers before this one may overlap it
  };
  std::vector<Piece> todo;
  for (const PixelRect& r : without_overlaps(damage)) todo.push_back({r, covers.size()});
  std::vector<DrawPass> passes;
  while (!todo.empty()) {
    const Piece p = todo.back();
    todo.pop_back();
    if (p.rect.empty()) continue;
    std::size_t k = p.limit;
    PixelRect hidden;
    // A split adds a pass and at most four pieces: planned and waiting stay within kMaxPasses.
    if (passes.size() + todo.size() + 5 <= kMaxPasses) {
      while (k > 0 && hidden.empty()) {
        hidden = covers[--k].rect.intersected(p.rect);
        if (hidden.area() < kMinCoverArea || 2 * hidden.area() < p.rect.area()) hidden = {};
      }
    }
    if (hidden.empty()) {
      passes.push_back({p.rect, 0, true});
      continue;
    }
    passes.push_back({hidden, covers[k].command, false, static_cast<std::ptrdiff_t>(k)});
    // What is left above, below, left and right of it; the covers after k do not overlap it.
    const PixelRect& r = p.rect;
    todo.push_back({{r.x0, r.y0, r.x1, hidden.y0}, k});
    todo.push_back({{r.x0, hidden.y1, r.x1, r.y1}, k});
    todo.push_back({{r.x0, hidden.y0, hidden.x0, hidden.y1}, k});
    todo.push_back({{hidden.x1, hidden.y0, r.x1, hidden.y1}, k});
  }
  return passes;
}

}  // namespace es::studio
