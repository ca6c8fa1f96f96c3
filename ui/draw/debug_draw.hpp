#pragma once
// Batched debug draw, GL side: one program, vertex array and streaming buffer per primitive
// kind; draws a DrawList's layers in order with a handful of draw calls each.
#include <cstdint>
#include <memory>
#include <vector>

#include "ui/draw/draw_list.hpp"
#include "ui/draw/font.hpp"
#include "ui/gl/shader_program.hpp"

namespace es::ui {

class DebugDraw {
 public:
  // Needs a current GL 3.3 context; uploads the atlas of `font`.
  explicit DebugDraw(const Font& font = default_font());
  ~DebugDraw();
  DebugDraw(const DebugDraw&) = delete;
  DebugDraw& operator=(const DebugDraw&) = delete;

  // Draws into the bound framebuffer of size frame_w x frame_h.
  void draw(const DrawList& dl, int frame_w, int frame_h);

 private:
  struct Batch {
    unsigned vao = 0, vbo = 0;
  };
  Batch make_batch(int kind);
  void upload(Batch& b, const void* data, std::size_t bytes);

  // Lines are drawn as indexed quads (shaders/line.vert.glsl): the DrawList's vertex pairs are
  // expanded into four corners each, and one index buffer, grown as needed, joins them.
  struct LineCorner {
    float x0, y0, z0, x1, y1, z1;
    std::uint32_t color;
    float half_width, corner;
  };
  void draw_lines(const std::vector<LineVertex>& lines);

  ShaderProgram line_, point_, mesh_, text_;
  Batch lines_, points_, meshes_, texts_;
  unsigned line_indices_ = 0;
  std::size_t line_index_segments_ = 0;   // segments the index buffer covers
  std::vector<LineCorner> line_corners_;  // scratch, kept to reuse its storage
  unsigned atlas_ = 0;
};

}  // namespace es::ui
