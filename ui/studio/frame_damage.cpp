#include "ui/studio/frame_damage.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace es::studio {

PixelRect PixelRect::united(const PixelRect& o) const {
  if (empty()) return o;
  if (o.empty()) return *this;
  return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

PixelRect PixelRect::intersected(const PixelRect& o) const {
  PixelRect r{std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
  return r.empty() ? PixelRect{} : r;
}

namespace {

bool same(const ImDrawVert (&a)[3], const ImDrawVert (&b)[3]) {
  // ImDrawVert is two ImVec2 and a colour: no padding, so its bytes are its value.
  static_assert(sizeof(ImDrawVert) == 2 * sizeof(ImVec2) + sizeof(ImU32));
  return std::memcmp(a, b, sizeof a) == 0;
}

bool same_clip(const ImVec4& a, const ImVec4& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}

// A float coordinate's pixel bounds, clamped so that huge or NaN values cannot overflow an int.
int floor_px(float v) {
  return std::isnan(v) ? 0 : static_cast<int>(std::clamp(std::floor(v), -1e6f, 1e6f));
}
int ceil_px(float v) {
  return std::isnan(v) ? 0 : static_cast<int>(std::clamp(std::ceil(v), -1e6f, 1e6f));
}

// Adds `r` to at most FrameDamage::kMaxRects rectangles, merging the pair whose union adds the
// fewest pixels when there would be more.
void add_rect(std::vector<PixelRect>& rects, const PixelRect& r) {
  if (r.empty()) return;
  for (const PixelRect& q : rects) {
    if (q.united(r) == q) return;  // already inside one
  }
  rects.push_back(r);
  if (static_cast<int>(rects.size()) <= FrameDamage::kMaxRects) return;
  std::size_t bi = 0, bj = 1;
  std::int64_t best = std::numeric_limits<std::int64_t>::max();
  for (std::size_t i = 0; i < rects.size(); ++i) {
    for (std::size_t j = i + 1; j < rects.size(); ++j) {
      const std::int64_t added = rects[i].united(rects[j]).area() - rects[i].area() - rects[j].area();
      if (added < best) best = added, bi = i, bj = j;
    }
  }
  rects[bi] = rects[bi].united(rects[bj]);
  rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(bj));
}

}  // namespace

PixelRect triangle_pixels(const ImVec2& a, const ImVec2& b, const ImVec2& c) {
  return {floor_px(std::min({a.x, b.x, c.x})), floor_px(std::min({a.y, b.y, c.y})), ceil_px(std::max({a.x, b.x, c.x})),
          ceil_px(std::max({a.y, b.y, c.y}))};
}

bool FrameDamage::flatten(const ImDrawList& list, std::vector<Triangle>& out) {
  out.clear();
  for (const ImDrawCmd& cmd : list.CmdBuffer) {
    if (cmd.UserCallback) return false;
    for (unsigned i = 0; i + 2 < cmd.ElemCount; i += 3) {
      Triangle& t = out.emplace_back();
      for (int k = 0; k < 3; ++k) t.v[k] = list.VtxBuffer[cmd.VtxOffset + list.IdxBuffer[cmd.IdxOffset + i + k]];
      t.clip = cmd.ClipRect;
      t.texture = cmd.TextureId;
    }
  }
  return true;
}

void FrameDamage::add(std::vector<PixelRect>& rects, const Triangle& t) const {
  // One pixel more on each side against rounding in the rasteriser's fixed point.
  const PixelRect shaded = triangle_pixels(t.v[0].pos, t.v[1].pos, t.v[2].pos);
  const PixelRect box{shaded.x0 - 1, shaded.y0 - 1, shaded.x1 + 1, shaded.y1 + 1};
  const PixelRect clip{floor_px(t.clip.x), floor_px(t.clip.y), ceil_px(t.clip.z), ceil_px(t.clip.w)};
  add_rect(rects, box.intersected(clip).intersected(PixelRect{0, 0, width_, height_}));
}

std::vector<PixelRect> FrameDamage::compare(const ImDrawData& frame) {
  const int w = static_cast<int>(frame.DisplaySize.x), h = static_cast<int>(frame.DisplaySize.y);
  const PixelRect all{0, 0, w, h};
  std::vector<List>& now = next_;  // last frame but one's buffers, reused (no allocation per frame)
  now.resize(static_cast<std::size_t>(std::max(frame.CmdListsCount, 0)));
  bool whole = !valid_ || w != width_ || h != height_ || frame.DisplayPos.x != 0 || frame.DisplayPos.y != 0 ||
               frame.FramebufferScale.x != 1 || frame.FramebufferScale.y != 1 || now.size() != last_.size();
  for (std::size_t i = 0; i < now.size(); ++i) {
    now[i].owner = frame.CmdLists[i];
    if (!flatten(*frame.CmdLists[i], now[i].triangles)) whole = true;
    if (!whole && now[i].owner != last_[i].owner) whole = true;
  }
  width_ = w;
  height_ = h;
  std::vector<PixelRect> rects;
  if (!whole) {
    for (std::size_t i = 0; i < now.size(); ++i) {
      const std::vector<Triangle>& a = last_[i].triangles;
      const std::vector<Triangle>& b = now[i].triangles;
      const auto equal = [](const Triangle& p, const Triangle& q) {
        return p.texture == q.texture && same_clip(p.clip, q.clip) && same(p.v, q.v);
      };
      if (a.size() == b.size()) {
        // Same count: triangle k of one frame stands where triangle k of the other did.
        for (std::size_t k = 0; k < a.size(); ++k) {
          if (!equal(a[k], b[k])) add(rects, a[k]), add(rects, b[k]);
        }
        continue;
      }
      // A count changed (text grew, a widget appeared): what precedes and follows the change.
      std::size_t prefix = 0;
      while (prefix < a.size() && prefix < b.size() && equal(a[prefix], b[prefix])) ++prefix;
      std::size_t suffix = 0;
      while (suffix < a.size() - prefix && suffix < b.size() - prefix &&
             equal(a[a.size() - 1 - suffix], b[b.size() - 1 - suffix]))
        ++suffix;
      for (std::size_t k = prefix; k < a.size() - suffix; ++k) add(rects, a[k]);
      for (std::size_t k = prefix; k < b.size() - suffix; ++k) add(rects, b[k]);
    }
  } else if (!all.empty()) {
    rects.push_back(all);
  }
  std::swap(last_, next_);
  valid_ = true;
  return rects;
}

}  // namespace es::studio
