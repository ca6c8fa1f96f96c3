#pragma once
// Batched debug draw, GL side: one program, vertex array and streaming buffer per primitive
// kind; draws a DrawList's layers in order with a handful of draw calls each.
#include <memory>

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

  ShaderProgram line_, point_, mesh_, text_;
  Batch lines_, points_, meshes_, texts_;
  unsigned atlas_ = 0;
};

}  // namespace es::ui
