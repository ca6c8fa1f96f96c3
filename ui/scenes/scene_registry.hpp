#pragma once
// The UI's counterpart of the task registry (engine/tasks/task_registry.hpp): what each task
// looks like. A task registers its pictures from one file of its own here (reacher_pictures.cpp,
// ...): the views `empowered export --view NAME` draws from a run directory, and its figure set
// (`empowered figures`). The views every task shares need only its outcome space and are not
// listed: "outcomes" and "curves". The live window's part of a task (its Scene panel: cameras,
// editing tools, clicks) is registered by the same task under ui/studio/scenes/.
#include <functional>
#include <string>
#include <vector>

#include "ui/data/run_data.hpp"
#include "ui/draw/draw_list.hpp"
#include "ui/export/figure_layout.hpp"

namespace es::ui {

struct TaskView {
  std::string name;  // as in `export --view NAME`; unique over all tasks and the shared views
  std::string description;
  // Draws the samples of `trial` at `iteration` (-1: the last) into `panel`; InputError for a
  // trial or iteration the run does not have.
  std::function<void(DrawList& dl, const RunData& run, int trial, int iteration, const Rect& panel)> draw;
};

struct TaskPictures {
  std::string task;  // a TaskEntry's name
  std::vector<TaskView> views;
  // The task's figures from runs of it (one or several), named fig<N>_<what>.
  std::function<std::vector<FigureFile>(const std::vector<const RunData*>& runs)> figures;
};

const std::vector<TaskPictures>& scene_registry();
// Null for a task that registered no pictures (it still has the shared views).
const TaskPictures* find_pictures(const std::string& task);

// The views every task has.
inline const std::vector<std::string>& shared_view_names() {
  static const std::vector<std::string> names{"outcomes", "curves"};
  return names;
}
// The task's first view; "outcomes" for a task without views of its own.
std::string default_view(const std::string& task);
// Every view name, the tasks' first: "reacher, table-tennis, table-top, ..., outcomes, curves".
std::string view_names();

}  // namespace es::ui
