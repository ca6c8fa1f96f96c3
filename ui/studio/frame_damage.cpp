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

// Whether both coordinates are whole numbers a rasteriser's fixed point holds exactly.
bool whole_pixel(const ImVec2& p) {
  return std::abs(p.x) < 1e6f && std::abs(p.y) < 1e6f && p.x == std::floor(p.x) && p.y == std::floor(p.y);
}

}  // namespace

RectPair cheapest_pair(const std::vector<PixelRect>& rects) {
  RectPair best{0, 1, std::numeric_limits<std::int64_t>::max()};
  for (std::size_t i = 0; i < rects.size(); ++i) {
    for (std::size_t j = i + 1; j < rects.size(); ++j) {
      const std::int64_t added = rects[i].united(rects[j]).area() - rects[i].area() - rects[j].area();
      if (added < best.added) best = {i, j, added};
    }
  }
  return best;
}

void merge_pair(std::vector<PixelRect>& rects, const RectPair& pair) {
  rects[pair.i] = rects[pair.i].united(rects[pair.j]);
  rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(pair.j));
}

void add_merging(std::vector<PixelRect>& rects, const PixelRect& r, std::size_t max_rects) {
  if (r.empty()) return;
  for (const PixelRect& q : rects) {
    if (q.united(r) == q) return;  // already inside one
  }
  rects.push_back(r);
  while (rects.size() > std::max<std::size_t>(max_rects, 1)) merge_pair(rects, cheapest_pair(rects));
}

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
  // One pixel more on each side against rounding in the rasteriser's fixed point, but for a
  // triangle whose corners are whole pixels (a picture's quad, a frame's border): nothing rounds
  // them, and the margin made four one-pixel strips around each new picture, each a pass of its
  // own (a draw call of every list meeting it) and a copy to the screen.
  const PixelRect shaded = triangle_pixels(t.v[0].pos, t.v[1].pos, t.v[2].pos);
  const int margin = whole_pixel(t.v[0].pos) && whole_pixel(t.v[1].pos) && whole_pixel(t.v[2].pos) ? 0 : 1;
  const PixelRect box{shaded.x0 - margin, shaded.y0 - margin, shaded.x1 + margin, shaded.y1 + margin};
  const PixelRect clip{floor_px(t.clip.x), floor_px(t.clip.y), ceil_px(t.clip.z), ceil_px(t.clip.w)};
  add_merging(rects, box.intersected(clip).intersected(PixelRect{0, 0, width_, height_}), kMaxRects);
}

bool FrameDamage::same_triangle(const Triangle& p, const Triangle& q) {
  return p.texture == q.texture && same_clip(p.clip, q.clip) && same(p.v, q.v);
}

void FrameDamage::add_changed(std::vector<PixelRect>& rects, const std::vector<Triangle>& a,
                              const std::vector<Triangle>& b) {
  // What precedes and follows every change: compared first, as most lists are unchanged.
  std::size_t prefix = 0;
  while (prefix < a.size() && prefix < b.size() && same_triangle(a[prefix], b[prefix])) ++prefix;
  std::size_t suffix = 0;
  while (suffix < a.size() - prefix && suffix < b.size() - prefix &&
         same_triangle(a[a.size() - 1 - suffix], b[b.size() - 1 - suffix]))
    ++suffix;
  const std::size_t end_a = a.size() - suffix, end_b = b.size() - suffix;
  // Between them, a walk that pairs equal triangles in order: after a change it looks for the
  // nearest place, at most kResyncReach triangles on in either frame, where kResyncRun triangles
  // agree again (a number that grew by a glyph shifts what follows it by two triangles), and
  // takes what it skipped as changed. Any pairing of equal triangles in order keeps the damage
  // exact (see the header); a closer one only makes it smaller. The search is bounded: past
  // kResyncBudget candidate places per triangle between prefix and suffix (and a few searches
  // more), the rest is taken as changed, so a list that changed whole costs a few comparisons a
  // triangle, not a minimal diff's quadratic worst case (dtl's O(NP) allocates a path entry per
  // step as well).
  std::size_t i = prefix, j = prefix;
  const std::size_t middle = (end_a - prefix) + (end_b - prefix);
  std::size_t budget = kResyncBudget * middle + 4 * kResyncReach * kResyncReach;
  const auto run_agrees = [&](std::size_t x, std::size_t y) {
    for (std::size_t r = 0; r < kResyncRun; ++r, ++x, ++y) {
      if (x >= a.size() || y >= b.size()) return x >= a.size() && y >= b.size();  // both ended
      if (!same_triangle(a[x], b[y])) return false;
    }
    return true;
  };
  while (i < end_a && j < end_b) {
    if (same_triangle(a[i], b[j])) {
      ++i, ++j;
      continue;
    }
    // The nearest place again in step, by the triangles skipped in both frames together. None
    // within reach: a long change, whose first stretch is taken as changed before looking again.
    std::size_t skip_a = std::min(kResyncReach / 2, end_a - i), skip_b = std::min(kResyncReach / 2, end_b - j);
    bool found = false;
    for (std::size_t skipped = 1; skipped <= 2 * kResyncReach && !found && budget > 0; ++skipped) {
      for (std::size_t da = skipped > kResyncReach ? skipped - kResyncReach : 0;
           da <= std::min(skipped, kResyncReach) && budget > 0; ++da) {
        const std::size_t db = skipped - da;
        if (i + da >= end_a || j + db >= end_b) continue;  // past a change's end: the walk's end
        --budget, ++resync_checks_;
        if (run_agrees(i + da, j + db)) {
          skip_a = da, skip_b = db, found = true;
          break;
        }
      }
    }
    if (budget == 0) break;
    for (std::size_t k = 0; k < skip_a; ++k) add(rects, a[i + k]);
    for (std::size_t k = 0; k < skip_b; ++k) add(rects, b[j + k]);
    i += skip_a, j += skip_b;
  }
  for (; i < end_a; ++i) add(rects, a[i]);
  for (; j < end_b; ++j) add(rects, b[j]);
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
  resync_checks_ = 0;
  if (!whole) {
    for (std::size_t i = 0; i < now.size(); ++i) {
      add_changed(rects, last_[i].triangles, now[i].triangles);
    }
  } else if (!all.empty()) {
    rects.push_back(all);
  }
  std::swap(last_, next_);
  valid_ = true;
  return rects;
}

}  // namespace es::studio
