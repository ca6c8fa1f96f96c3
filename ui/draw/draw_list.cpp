#include "ui/draw/draw_list.hpp"

#include <cmath>
#include <numbers>

namespace es::ui {

Eigen::Matrix4f pixel_transform(float w, float h) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = 2.0f / w;
  m(1, 1) = -2.0f / h;
  m(0, 3) = -1.0f;
  m(1, 3) = 1.0f;
  return m;
}

Eigen::Matrix4f pixel_transform(const Rect& r) {
  Eigen::Matrix4f m = pixel_transform(r.w, r.h);
  m(0, 3) -= m(0, 0) * r.x;
  m(1, 3) -= m(1, 1) * r.y;
  return m;
}

Layer& DrawList::begin_overlay(const Rect& panel) {
  return begin_layer(pixel_transform(panel), panel, false);
}

Layer& DrawList::begin_layer(const Eigen::Matrix4f& transform, Rect viewport, bool depth_test) {
  Layer& l = layers_.emplace_back();
  l.transform = transform;
  l.viewport = viewport;
  l.depth_test = depth_test;
  return l;
}

Layer& DrawList::begin_overlay(float frame_w, float frame_h) {
  return begin_layer(pixel_transform(frame_w, frame_h), Rect{0, 0, frame_w, frame_h}, false);
}

Layer& DrawList::layer() {
  if (layers_.empty()) layers_.emplace_back();
  return layers_.back();
}

void DrawList::line(const Eigen::Vector3f& a, const Eigen::Vector3f& b, Color c, float width) {
  auto& v = layer().lines;
  v.push_back({a.x(), a.y(), a.z(), c.packed(), width});
  v.push_back({b.x(), b.y(), b.z(), c.packed(), width});
}
void DrawList::line(const Eigen::Vector2f& a, const Eigen::Vector2f& b, Color c, float width) {
  line(Eigen::Vector3f(a.x(), a.y(), 0), Eigen::Vector3f(b.x(), b.y(), 0), c, width);
}

namespace {
// Where `p` lands in the layer's viewport, in pixels (false if behind the eye or no viewport).
bool layer_pixel(const Layer& l, const Eigen::Vector3f& p, Eigen::Vector2f& out) {
  if (l.viewport.w <= 0 || l.viewport.h <= 0) return false;
  const Eigen::Vector4f c = l.transform * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
  if (!(c.w() > 1e-6f)) return false;
  out = Eigen::Vector2f(c.x() / c.w() * 0.5f * l.viewport.w, c.y() / c.w() * 0.5f * l.viewport.h);
  return true;
}

template <class P>
Eigen::Vector3f lift(const P& p) {
  if constexpr (P::RowsAtCompileTime == 2) {
    return Eigen::Vector3f(p.x(), p.y(), 0.0f);
  } else {
    return p;
  }
}

// A polyline's points closer than kMinPolylineStep pixels to the last point kept are left out
// (the last point always stays): a puck slide or a ball path sampled at the physics rate has
// hundreds of steps under a pixel long, and every segment is two triangles for the software
// rasteriser to set up on the calling thread. The drawn line moves by well under a pixel.
constexpr float kMinPolylineStep = 1.0f;

template <class P>
void add_polyline(DrawList& dl, const std::vector<P>& p, Color c, float width, bool closed) {
  if (p.size() < 2) return;
  const Layer& l = dl.layer();
  Eigen::Vector3f kept = lift(p.front());
  Eigen::Vector2f kept_px = Eigen::Vector2f::Zero();  // (read only while on screen)
  bool kept_on_screen = layer_pixel(l, kept, kept_px);
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Eigen::Vector3f q = lift(p[i]);
    Eigen::Vector2f q_px = Eigen::Vector2f::Zero();  // left alone off screen, and copied
    const bool on_screen = layer_pixel(l, q, q_px);
    const bool last = i + 1 == p.size();
    if (!last && on_screen && kept_on_screen && (q_px - kept_px).norm() < kMinPolylineStep) continue;
    dl.line(kept, q, c, width);
    kept = q;
    kept_px = q_px;
    kept_on_screen = on_screen;
  }
  if (closed && p.size() > 2) dl.line(lift(p.back()), lift(p.front()), c, width);
}
}  // namespace

void DrawList::polyline(const std::vector<Eigen::Vector3f>& p, Color c, float width, bool closed) {
  add_polyline(*this, p, c, width, closed);
}
void DrawList::polyline(const std::vector<Eigen::Vector2f>& p, Color c, float width, bool closed) {
  add_polyline(*this, p, c, width, closed);
}

void DrawList::point(const Eigen::Vector3f& p, Color c, float size, Color outline) {
  layer().points.push_back({p.x(), p.y(), p.z(), c.packed(), size, outline.packed()});
}
void DrawList::point(const Eigen::Vector2f& p, Color c, float size, Color outline) {
  point(Eigen::Vector3f(p.x(), p.y(), 0), c, size, outline);
}

void DrawList::triangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c, Color color,
                        const Eigen::Vector3f& n) {
  auto& v = layer().triangles;
  for (const auto* p : {&a, &b, &c}) v.push_back({p->x(), p->y(), p->z(), n.x(), n.y(), n.z(), color.packed()});
}
void DrawList::triangle(const Eigen::Vector3f* p, const Eigen::Vector3f* n, Color color) {
  auto& v = layer().triangles;
  for (int i = 0; i < 3; ++i) {
    v.push_back({p[i].x(), p[i].y(), p[i].z(), n[i].x(), n[i].y(), n[i].z(), color.packed()});
  }
}

void DrawList::quad(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& c,
                    const Eigen::Vector2f& d, Color color) {
  auto v3 = [](const Eigen::Vector2f& p) { return Eigen::Vector3f(p.x(), p.y(), 0); };
  triangle(v3(a), v3(b), v3(c), color);
  triangle(v3(a), v3(c), v3(d), color);
}

void DrawList::rect_filled(float x0, float y0, float x1, float y1, Color color) {
  quad({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, color);
}

void DrawList::rect_outline(float x0, float y0, float x1, float y1, Color color, float width) {
  polyline(std::vector<Eigen::Vector2f>{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, color, width, true);
}

void DrawList::circle_filled(const Eigen::Vector2f& center, float radius, Color color, int segments) {
  const Eigen::Vector3f c(center.x(), center.y(), 0);
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(segments);
    const float a1 = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i + 1) / static_cast<float>(segments);
    triangle(c, c + radius * Eigen::Vector3f(std::cos(a0), std::sin(a0), 0),
             c + radius * Eigen::Vector3f(std::cos(a1), std::sin(a1), 0), color);
  }
}

void DrawList::circle_outline(const Eigen::Vector2f& center, float radius, Color color, float width, int segments) {
  std::vector<Eigen::Vector2f> p;
  for (int i = 0; i < segments; ++i) {
    const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(segments);
    p.push_back(center + radius * Eigen::Vector2f(std::cos(a), std::sin(a)));
  }
  polyline(p, color, width, true);
}

void DrawList::glyph(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1, Color c) {
  const Eigen::Vector2f corners[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  glyph(corners, u0, v0, u1, v1, c);
}

void DrawList::glyph(const Eigen::Vector2f* q, float u0, float v0, float u1, float v1, Color c) {
  auto& t = layer().text;
  const std::uint32_t p = c.packed();
  const TextVertex a{q[0].x(), q[0].y(), u0, v0, p}, b{q[1].x(), q[1].y(), u1, v0, p};
  const TextVertex d{q[2].x(), q[2].y(), u1, v1, p}, e{q[3].x(), q[3].y(), u0, v1, p};
  t.insert(t.end(), {a, b, d, a, d, e});
}

}  // namespace es::ui
