#include "ui/draw/debug_draw.hpp"

#include <algorithm>
#include <cstddef>

#include "ui/gl/gl.hpp"
#include "ui/gl/gl_loader.hpp"

namespace es::ui {
namespace {
enum Kind { kLine, kPoint, kMesh, kText };

void attrib(GLuint index, GLint size, GLenum type, bool normalized, GLsizei stride, std::size_t offset) {
  glEnableVertexAttribArray(index);
  glVertexAttribPointer(index, size, type, normalized ? GL_TRUE : GL_FALSE, stride,
                        reinterpret_cast<const void*>(offset));
}
}  // namespace

DebugDraw::DebugDraw(const Font& font)
    : line_("line.vert.glsl", "", "line.frag.glsl"),
      point_("point.vert.glsl", "point.geom.glsl", "point.frag.glsl"),
      mesh_("mesh.vert.glsl", "", "mesh.frag.glsl"),
      text_("text.vert.glsl", "", "text.frag.glsl") {
  lines_ = make_batch(kLine);
  points_ = make_batch(kPoint);
  meshes_ = make_batch(kMesh);
  texts_ = make_batch(kText);
  glGenTextures(1, &atlas_);
  glBindTexture(GL_TEXTURE_2D, atlas_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, font.atlas_width(), font.atlas_height(), 0, GL_RED, GL_UNSIGNED_BYTE,
               font.atlas_pixels());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  check_gl("DebugDraw setup");
}

DebugDraw::~DebugDraw() {
  glDeleteBuffers(1, &line_indices_);
  for (Batch* b : {&lines_, &points_, &meshes_, &texts_}) {
    glDeleteBuffers(1, &b->vbo);
    glDeleteVertexArrays(1, &b->vao);
  }
  glDeleteTextures(1, &atlas_);
}

DebugDraw::Batch DebugDraw::make_batch(int kind) {
  Batch b;
  glGenVertexArrays(1, &b.vao);
  glGenBuffers(1, &b.vbo);
  glBindVertexArray(b.vao);
  glBindBuffer(GL_ARRAY_BUFFER, b.vbo);
  switch (kind) {
    case kLine: {
      const GLsizei s = sizeof(LineCorner);
      attrib(0, 3, GL_FLOAT, false, s, offsetof(LineCorner, x0));
      attrib(1, 3, GL_FLOAT, false, s, offsetof(LineCorner, x1));
      attrib(2, 4, GL_UNSIGNED_BYTE, true, s, offsetof(LineCorner, color));
      attrib(3, 1, GL_FLOAT, false, s, offsetof(LineCorner, half_width));
      attrib(4, 1, GL_FLOAT, false, s, offsetof(LineCorner, corner));
      glGenBuffers(1, &line_indices_);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, line_indices_);  // part of the vertex array's state
      break;
    }
    case kPoint: {
      const GLsizei s = sizeof(PointVertex);
      attrib(0, 3, GL_FLOAT, false, s, offsetof(PointVertex, x));
      attrib(1, 4, GL_UNSIGNED_BYTE, true, s, offsetof(PointVertex, color));
      attrib(2, 1, GL_FLOAT, false, s, offsetof(PointVertex, size));
      attrib(3, 4, GL_UNSIGNED_BYTE, true, s, offsetof(PointVertex, outline));
      break;
    }
    case kMesh: {
      const GLsizei s = sizeof(MeshVertex);
      attrib(0, 3, GL_FLOAT, false, s, offsetof(MeshVertex, x));
      attrib(1, 3, GL_FLOAT, false, s, offsetof(MeshVertex, nx));
      attrib(2, 4, GL_UNSIGNED_BYTE, true, s, offsetof(MeshVertex, color));
      break;
    }
    default: {
      const GLsizei s = sizeof(TextVertex);
      attrib(0, 2, GL_FLOAT, false, s, offsetof(TextVertex, x));
      attrib(1, 2, GL_FLOAT, false, s, offsetof(TextVertex, u));
      attrib(2, 4, GL_UNSIGNED_BYTE, true, s, offsetof(TextVertex, color));
      break;
    }
  }
  glBindVertexArray(0);
  return b;
}

void DebugDraw::upload(Batch& b, const void* data, std::size_t bytes) {
  glBindVertexArray(b.vao);
  glBindBuffer(GL_ARRAY_BUFFER, b.vbo);
  // Orphan the old storage so the driver need not wait for the previous frame's draws.
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STREAM_DRAW);
}

void DebugDraw::draw_lines(const std::vector<LineVertex>& lines) {
  const std::size_t segments = lines.size() / 2;
  line_corners_.resize(4 * segments);
  for (std::size_t k = 0; k < segments; ++k) {
    const LineVertex& a = lines[2 * k];
    const LineVertex& b = lines[2 * k + 1];
    const float half_width = 0.5f * std::max(a.width, b.width);
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t color = i < 2 ? a.color : b.color;
      line_corners_[4 * k + i] = {a.x, a.y, a.z, b.x, b.y, b.z, color, half_width, static_cast<float>(i)};
    }
  }
  upload(lines_, line_corners_.data(), line_corners_.size() * sizeof(LineCorner));
  if (segments > line_index_segments_) {
    // Two triangles per quad, in the order of the strip the geometry shader emitted.
    const std::size_t capacity = std::max<std::size_t>(2 * line_index_segments_, segments);
    std::vector<GLuint> indices(6 * capacity);
    for (std::size_t k = 0; k < capacity; ++k) {
      const GLuint v = static_cast<GLuint>(4 * k);
      const GLuint quad[6] = {v, v + 1, v + 2, v + 2, v + 1, v + 3};
      std::copy(quad, quad + 6, indices.begin() + static_cast<std::ptrdiff_t>(6 * k));
    }
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data(),
                 GL_STATIC_DRAW);
    line_index_segments_ = capacity;
  }
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(6 * segments), GL_UNSIGNED_INT, nullptr);
}

void DebugDraw::draw(const DrawList& dl, int frame_w, int frame_h) {
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_MULTISAMPLE);
  glDisable(GL_CULL_FACE);
  for (const Layer& l : dl.layers()) {
    Rect vp = l.viewport;
    if (vp.w <= 0 || vp.h <= 0) vp = Rect{0, 0, static_cast<float>(frame_w), static_cast<float>(frame_h)};
    // Rect is top-left based; GL counts rows from the bottom.
    const GLint x = static_cast<GLint>(vp.x), y = static_cast<GLint>(frame_h - vp.bottom());
    const GLsizei w = static_cast<GLsizei>(vp.w), h = static_cast<GLsizei>(vp.h);
    glViewport(x, y, w, h);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, w, h);
    if (l.depth_test) {
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LEQUAL);
      glClear(GL_DEPTH_BUFFER_BIT);
    } else {
      glDisable(GL_DEPTH_TEST);
    }
    const Eigen::Vector2f viewport(static_cast<float>(w), static_cast<float>(h));
    if (!l.triangles.empty()) {
      mesh_.use();
      mesh_.set("u_transform", l.transform);
      mesh_.set("u_lit", l.lit ? 1 : 0);
      mesh_.set("u_light_dir", l.light_dir);
      mesh_.set("u_eye", l.eye);
      upload(meshes_, l.triangles.data(), l.triangles.size() * sizeof(MeshVertex));
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(l.triangles.size()));
    }
    if (!l.lines.empty()) {
      line_.use();
      line_.set("u_transform", l.transform);
      line_.set("u_viewport", viewport);
      draw_lines(l.lines);
    }
    if (!l.points.empty()) {
      point_.use();
      point_.set("u_transform", l.transform);
      point_.set("u_viewport", viewport);
      upload(points_, l.points.data(), l.points.size() * sizeof(PointVertex));
      glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(l.points.size()));
    }
    if (!l.text.empty()) {
      glDisable(GL_DEPTH_TEST);
      text_.use();
      text_.set("u_transform", l.transform);
      text_.set("u_atlas", 0);
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, atlas_);
      upload(texts_, l.text.data(), l.text.size() * sizeof(TextVertex));
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(l.text.size()));
    }
  }
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glViewport(0, 0, frame_w, frame_h);
}

}  // namespace es::ui
