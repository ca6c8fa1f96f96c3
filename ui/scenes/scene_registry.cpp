#include "ui/scenes/scene_registry.hpp"

#include "ui/scenes/puck_pictures.hpp"
#include "ui/scenes/reacher_pictures.hpp"
#include "ui/scenes/table_tennis_pictures.hpp"

namespace es::ui {

const std::vector<TaskPictures>& scene_registry() {
  static const std::vector<TaskPictures> entries = [] {
    std::vector<TaskPictures> e;
    register_reacher_pictures(e);
    register_table_tennis_pictures(e);
    register_puck_pictures(e);
    return e;
  }();
  return entries;
}

const TaskPictures* find_pictures(const std::string& task) {
  for (const auto& p : scene_registry()) {
    if (p.task == task) return &p;
  }
  return nullptr;
}

std::string default_view(const std::string& task) {
  const TaskPictures* p = find_pictures(task);
  return p && !p->views.empty() ? p->views.front().name : shared_view_names().front();
}

std::string view_names() {
  std::string names;
  auto add = [&](const std::string& n) { names += (names.empty() ? "" : ", ") + n; };
  for (const auto& p : scene_registry()) {
    for (const auto& v : p.views) add(v.name);
  }
  for (const auto& n : shared_view_names()) add(n);
  return names;
}

}  // namespace es::ui
