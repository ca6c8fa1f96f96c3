#include "ui/studio/pass_triangles.hpp"

#include <algorithm>
#include <cmath>

namespace es::studio {

void PassTriangles::measure(const ImDrawData& frame) {
  boxes_.clear();
  first_box_.clear();
  own_commands_.clear();
  for (int l = 0; l < frame.CmdListsCount; ++l) {
    const ImDrawList& list = *frame.CmdLists[l];
    for (const ImDrawCmd& c : list.CmdBuffer) {
      first_box_.push_back(boxes_.size());
      own_commands_.push_back(c);
      if (c.UserCallback) continue;
      for (unsigned t = 0; t + 3 <= c.ElemCount; t += 3) {
        ImVec2 p[3];
        bool finite = true;
        for (unsigned k = 0; k < 3; ++k) {
          p[k] =
              list.VtxBuffer[static_cast<int>(c.VtxOffset + list.IdxBuffer[static_cast<int>(c.IdxOffset + t + k)])].pos;
          finite = finite && std::isfinite(p[k].x) && std::isfinite(p[k].y);
        }
        // What a non-finite corner draws is the driver's: such a triangle is kept in every pass.
        constexpr int kEverywhere = 1 << 29;
        boxes_.push_back(finite ? triangle_pixels(p[0], p[1], p[2])
                                : PixelRect{-kEverywhere, -kEverywhere, kEverywhere, kEverywhere});
      }
    }
  }
  first_box_.push_back(boxes_.size());
}

void PassTriangles::put_back_indices(ImDrawData& frame) {
  if (!swapped_) return;
  for (int l = 0; l < frame.CmdListsCount; ++l) frame.CmdLists[l]->IdxBuffer.swap(picked_[static_cast<std::size_t>(l)]);
  swapped_ = false;
}

bool PassTriangles::select(ImDrawData& frame, const PixelRect& rect, std::size_t first) {
  put_back_indices(frame);
  picked_.resize(static_cast<std::size_t>(frame.CmdListsCount));
  const float rx0 = static_cast<float>(rect.x0), ry0 = static_cast<float>(rect.y0);
  const float rx1 = static_cast<float>(rect.x1), ry1 = static_cast<float>(rect.y1);
  bool any = false;
  std::size_t k = 0;
  for (int l = 0; l < frame.CmdListsCount; ++l) {
    ImDrawList& list = *frame.CmdLists[l];
    ImVector<ImDrawIdx>& picked = picked_[static_cast<std::size_t>(l)];
    picked.resize(0);
    for (ImDrawCmd& c : list.CmdBuffer) {
      const ImDrawCmd& own = own_commands_[k];
      c = own;
      if (own.UserCallback) {
        ++k;
        continue;
      }
      const ImVec4 clip(std::max(own.ClipRect.x, rx0), std::max(own.ClipRect.y, ry0), std::min(own.ClipRect.z, rx1),
                        std::min(own.ClipRect.w, ry1));
      c.IdxOffset = static_cast<unsigned>(picked.Size);
      if (k >= first && clip.z > clip.x && clip.w > clip.y) {
        std::size_t b = first_box_[k];
        for (unsigned t = 0; t + 3 <= own.ElemCount; t += 3, ++b) {
          const PixelRect& box = boxes_[b];
          if (box.x1 <= clip.x || box.x0 >= clip.z || box.y1 <= clip.y || box.y0 >= clip.w) continue;
          for (unsigned e = t; e < t + 3; ++e) picked.push_back(list.IdxBuffer[static_cast<int>(own.IdxOffset + e)]);
        }
      }
      c.ElemCount = static_cast<unsigned>(picked.Size) - c.IdxOffset;
      c.ClipRect = c.ElemCount > 0 ? clip : ImVec4(0, 0, 0, 0);
      any = any || c.ElemCount > 0;
      ++k;
    }
  }
  for (int l = 0; l < frame.CmdListsCount; ++l) frame.CmdLists[l]->IdxBuffer.swap(picked_[static_cast<std::size_t>(l)]);
  swapped_ = true;
  return any;
}

void PassTriangles::restore(ImDrawData& frame) {
  put_back_indices(frame);
  std::size_t k = 0;
  for (int l = 0; l < frame.CmdListsCount; ++l) {
    for (ImDrawCmd& c : frame.CmdLists[l]->CmdBuffer) c = own_commands_[k++];
  }
}

}  // namespace es::studio
