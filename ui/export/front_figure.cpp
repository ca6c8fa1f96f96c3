#include "ui/export/front_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string_view>

#include "engine/algorithms/algorithm_registry.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/learning/table_preset.hpp"
#include "engine/sweep/sweep_directory.hpp"
#include "engine/tasks/task_registry.hpp"
#include "ui/draw/plot.hpp"

namespace es::ui {

std::string_view paper_table1_json();  // paper_tables.cpp
std::string_view paper_table2_json();

namespace {

constexpr float kWidth = 1800, kHeight = 760, kTop = 44, kLeftW = 840, kRightW = 660;
const Color kFrontBand = Color::rgb(0xffbf47, 150);

// Styles come from the algorithm registry: each reference algorithm (no beta) gets the next
// colour and marker of its own, in registry order; the beta algorithm's series share circles in a
// palette of their own; an algorithm this build does not know is a grey diamond.
int reference_index(const std::string& algorithm) {
  int k = 0;
  for (const AlgorithmEntry& e : algorithm_registry()) {
    if (e.uses_beta) continue;
    if (e.name == algorithm) return k;
    ++k;
  }
  return -1;
}

bool uses_beta(const std::string& algorithm) {
  const AlgorithmEntry* a = algorithm_or_null(algorithm);
  return a && a->uses_beta;
}

Color algorithm_color(const std::string& algorithm, int series) {
  static const Color references[] = {Color::rgb(0xd62728), Color::rgb(0x2ca02c), Color::rgb(0xff7f0e),
                                     Color::rgb(0x7f7f7f)};
  static const Color beta_series[] = {Color::rgb(0x1f77b4), Color::rgb(0x9467bd), Color::rgb(0x8c564b),
                                      Color::rgb(0x17becf), Color::rgb(0xe377c2)};
  if (const int k = reference_index(algorithm); k >= 0) return references[static_cast<std::size_t>(k) % 4];
  if (uses_beta(algorithm)) return beta_series[static_cast<std::size_t>(series) % 5];
  return Color::rgb(0x505050);
}

Marker algorithm_marker(const std::string& algorithm) {
  static const Marker references[] = {Marker::kSquare, Marker::kTriangle, Marker::kDiamond};
  if (const int k = reference_index(algorithm); k >= 0) return references[static_cast<std::size_t>(k) % 3];
  if (uses_beta(algorithm)) return Marker::kCircle;
  return Marker::kDiamond;
}

std::string algorithm_name(const std::string& algorithm) {
  const AlgorithmEntry* a = algorithm_or_null(algorithm);
  return a ? a->label : algorithm;
}

const AlgorithmEntry* beta_algorithm() {
  for (const AlgorithmEntry& e : algorithm_registry()) {
    if (e.uses_beta) return &e;
  }
  return nullptr;
}

MeanStd mean_std(const nlohmann::json& s, const char* key, const std::filesystem::path& file, std::size_t index) {
  const auto it = s.find(key);
  if (it == s.end() || !it->is_object()) {
    throw InputError("'" + file.string() + "': settings[" + std::to_string(index) + "] has no '" + key + "'");
  }
  const auto num = [&](const char* k) {
    const auto v = it->find(k);
    if (v == it->end() || !v->is_number() || !std::isfinite(v->get<double>())) {
      throw InputError("'" + file.string() + "': settings[" + std::to_string(index) + "]." + key + "." + k +
                       " is missing or not a finite number");
    }
    return v->get<double>();
  };
  return {num("mean"), num("std")};
}

bool has_mean(const nlohmann::json& s, const char* key) {
  const auto it = s.find(key);
  return it != s.end() && it->is_object() && it->contains("mean") && (*it)["mean"].is_number();
}

struct Box {
  double x0 = std::numeric_limits<double>::max(), x1 = -std::numeric_limits<double>::max(), y0 = x0, y1 = x1;
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  Camera2D camera(const Rect& area, double pad = 0.07) const {
    double a = x0, b = x1, c = y0, d = y1;
    if (a > b) a = 0, b = 1, c = 0, d = 1;
    if (!(b > a)) a -= 0.5, b += 0.5;
    if (!(d > c)) c -= 0.5, d += 0.5;
    const double px = pad * (b - a), py = pad * (d - c);
    return Camera2D::fit(area, {a - px, c - py}, {b + px, d + py}, false);
  }
};

// One scatter panel: x from `x_of`, the reward on y.
struct Item {
  const FrontSetting* setting = nullptr;
  const PaperRow* paper = nullptr;
  double x = 0, x_lo = 0, x_hi = 0, y = 0, y_lo = 0, y_hi = 0;
  Color color;
  Marker marker = Marker::kCircle;
};

// Places each beta label beside its point where it overlaps no other label, marker or error bar
// end (the first free of eight positions, else the least covered).
class LabelPlacer {
 public:
  static constexpr float kLabelGap = 4;
  explicit LabelPlacer(const Rect& area) : area_(area) {}
  void occupy(const Rect& r) { taken_.push_back(r); }
  void occupy_point(const Eigen::Vector2f& p, float r) { occupy({p.x() - r, p.y() - r, 2 * r, 2 * r}); }
  // The label's top-left corner.
  Eigen::Vector2f place(const Eigen::Vector2f& at, const Eigen::Vector2f& size) {
    const float d = 9;
    const Eigen::Vector2f offsets[] = {{d, -d - size.y()},
                                       {d, d},
                                       {-d - size.x(), -d - size.y()},
                                       {-d - size.x(), d},
                                       {d + 2, -0.5f * size.y()},
                                       {-d - 2 - size.x(), -0.5f * size.y()},
                                       {-0.5f * size.x(), -2 * d - size.y()},
                                       {-0.5f * size.x(), 2 * d}};
    float best = std::numeric_limits<float>::max();
    Eigen::Vector2f best_at = at + offsets[0];
    for (const auto& o : offsets) {
      const Rect r{at.x() + o.x(), at.y() + o.y(), size.x(), size.y()};
      float cost = 0;
      if (r.x < area_.x || r.right() > area_.right() || r.y < area_.y || r.bottom() > area_.bottom()) cost += 1e6f;
      for (const auto& t : taken_) cost += overlap(r, t);
      if (cost < best) best = cost, best_at = {r.x, r.y};
      if (cost == 0) break;
    }
    // With a gap on either side: labels side by side that merely touch read as one ("316β=1000").
    occupy({best_at.x() - kLabelGap, best_at.y(), size.x() + 2 * kLabelGap, size.y()});
    return best_at;
  }

 private:
  static float overlap(const Rect& a, const Rect& b) {
    const float w = std::min(a.right(), b.right()) - std::max(a.x, b.x);
    const float h = std::min(a.bottom(), b.bottom()) - std::max(a.y, b.y);
    return w > 0 && h > 0 ? w * h : 0;
  }
  Rect area_;
  std::vector<Rect> taken_;
};

// Returns where each item's marker is (pixels, items' order).
std::vector<Eigen::Vector2f> draw_panel(DrawList& dl, const Font& font, const Rect& panel,
                                        const std::vector<Item>& items, const std::vector<const FrontSetting*>& front,
                                        bool log_x, const AxesLabels& labels, const PlotStyle& style,
                                        const FrontSetting* ring = nullptr) {
  const auto tx = [&](double x) { return log_x ? std::log10(std::max(x, 1e-300)) : x; };
  Box box;
  for (const auto& it : items) {
    box.add(tx(it.x), it.paper ? it.y : it.y_lo);
    box.add(tx(it.x), it.paper ? it.y : it.y_hi);
    if (!it.paper) {
      if (!log_x || it.x_lo > 0) box.add(tx(it.x_lo), it.y);
      box.add(tx(it.x_hi), it.y);
    }
  }
  const Camera2D cam = box.camera(plot_area(panel, style));
  const Rect& a = cam.viewport;
  const auto px = [&](double x, double y) { return cam.to_pixel({tx(x), y}); };
  const auto clamp_x = [&](double x) {
    // A log axis has no room for mean - std <= 0: the bar runs to the axis.
    return log_x && !(x > 0) ? std::pow(10.0, cam.lo().x()) : x;
  };

  dl.begin_overlay(panel);
  draw_grid(dl, cam);
  dl.begin_overlay(a);  // clipped to the data area
  // The non-dominated settings, joined in order of outcome entropy.
  {
    std::vector<Eigen::Vector2f> band;
    for (const FrontSetting* s : front) {
      for (const auto& it : items) {
        if (it.setting == s) band.push_back(px(it.x, it.y));
      }
    }
    if (band.size() > 1) dl.polyline(band, kFrontBand, 11.0f);
    for (const auto& p : band) dl.circle_filled(p, 11.0f, kFrontBand);
  }
  // Series lines in beta order (measured: solid; the paper's: thin).
  std::map<std::pair<std::string, bool>, std::vector<const Item*>> lines;
  for (const auto& it : items) {
    const bool paper = it.paper != nullptr;
    const auto& beta = paper ? it.paper->beta : it.setting->beta;
    if (!beta) continue;
    lines[{paper ? std::string("paper") : it.setting->series, paper}].push_back(&it);
  }
  for (auto& [key, v] : lines) {
    std::stable_sort(v.begin(), v.end(), [](const Item* p, const Item* q) {
      const auto& bp = p->paper ? p->paper->beta : p->setting->beta;
      const auto& bq = q->paper ? q->paper->beta : q->setting->beta;
      return *bp < *bq;
    });
    std::vector<Eigen::Vector2f> line;
    for (const Item* it : v) line.push_back(px(it->x, it->y));
    if (line.size() > 1)
      dl.polyline(line, v.front()->color.with_alpha(key.second ? 120 : 255), key.second ? 1.2f : 2.0f);
  }
  // Error bars: one standard deviation over the seeds on both axes, with caps.
  for (const auto& it : items) {
    if (it.paper) continue;
    const Color c = it.color.with_alpha(200);
    const auto p0 = px(clamp_x(it.x_lo), it.y), p1 = px(it.x_hi, it.y);
    const auto q0 = px(it.x, it.y_lo), q1 = px(it.x, it.y_hi);
    dl.line(p0, p1, c, 1.4f);
    dl.line(q0, q1, c, 1.4f);
    dl.line(Eigen::Vector2f(p0.x(), p0.y() - 4), Eigen::Vector2f(p0.x(), p0.y() + 4), c, 1.4f);
    dl.line(Eigen::Vector2f(p1.x(), p1.y() - 4), Eigen::Vector2f(p1.x(), p1.y() + 4), c, 1.4f);
    dl.line(Eigen::Vector2f(q0.x() - 4, q0.y()), Eigen::Vector2f(q0.x() + 4, q0.y()), c, 1.4f);
    dl.line(Eigen::Vector2f(q1.x() - 4, q1.y()), Eigen::Vector2f(q1.x() + 4, q1.y()), c, 1.4f);
  }
  dl.begin_overlay(a);  // markers above the bars and lines
  for (const auto& it : items) {
    draw_marker(dl, px(it.x, it.y), it.marker, it.paper ? 13.0f : 12.0f, it.color, it.paper != nullptr);
  }
  // beta beside each Empowered point (and the paper's).
  LabelPlacer placer(a);
  for (const auto& it : items) {
    placer.occupy_point(px(it.x, it.y), 7);
    if (it.paper) continue;
    // The error bars, as thin boxes: a label may cross one only where nothing else is free.
    const auto p0 = px(clamp_x(it.x_lo), it.y), p1 = px(it.x_hi, it.y);
    const auto q0 = px(it.x, it.y_hi), q1 = px(it.x, it.y_lo);
    placer.occupy({p0.x(), p0.y() - 2, p1.x() - p0.x(), 4});
    placer.occupy({q0.x() - 2, q0.y(), 4, q1.y() - q0.y()});
  }
  dl.begin_overlay(panel);
  for (const auto& it : items) {
    const auto& beta = it.paper ? it.paper->beta : it.setting->beta;
    if (!beta) continue;
    const std::string text = "\u03b2=" + beta_text(*beta);
    const float size = it.paper ? 12.0f : 13.0f;
    const Eigen::Vector2f ext = font.measure(text, size);
    const Eigen::Vector2f at = placer.place(px(it.x, it.y), ext);
    font.draw(dl, at, text, {.size = size, .color = it.paper ? Color::rgb(0x707070) : colors::kText});
  }
  std::vector<Eigen::Vector2f> at;
  for (const auto& it : items) at.push_back(px(it.x, it.y));
  if (ring) {
    dl.begin_overlay(a);
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (items[i].setting == ring) dl.circle_outline(at[i], 11.0f, colors::kBlack, 2.0f);
    }
    dl.begin_overlay(panel);
  }
  draw_axes(dl, font, cam, labels, style);
  return at;
}

PlotStyle figure_style() {
  PlotStyle style;
  style.margin_left = 92;
  style.margin_top = 40;
  style.margin_right = 24;
  return style;
}

// The settings' markers and the paper's rows, on both panels, and the front in entropy order.
struct PanelItems {
  std::vector<Item> entropy, area;
  std::vector<const FrontSetting*> front;
  std::vector<std::string> series;  // Empowered curves, one colour each
};

PanelItems panel_items(const FrontData& data) {
  PanelItems p;
  for (const auto& s : data.settings) {
    if (s.beta && std::find(p.series.begin(), p.series.end(), s.series) == p.series.end()) p.series.push_back(s.series);
  }
  const auto series_index = [&](const std::string& name) {
    return static_cast<int>(std::find(p.series.begin(), p.series.end(), name) - p.series.begin());
  };
  for (const auto& s : data.settings) {
    Item it;
    it.setting = &s;
    it.color = algorithm_color(s.algorithm, s.beta ? series_index(s.series) : 0);
    it.marker = algorithm_marker(s.algorithm);
    it.y = s.reward.mean, it.y_lo = s.reward.mean - s.reward.std, it.y_hi = s.reward.mean + s.reward.std;
    Item e = it, a = it;
    e.x = s.outcome_entropy.mean, e.x_lo = e.x - s.outcome_entropy.std, e.x_hi = e.x + s.outcome_entropy.std;
    a.x = s.outcome_area.mean, a.x_lo = a.x - s.outcome_area.std, a.x_hi = a.x + s.outcome_area.std;
    p.entropy.push_back(e);
    if (a.x > 0) p.area.push_back(a);
    if (s.non_dominated) p.front.push_back(&s);
  }
  std::stable_sort(p.front.begin(), p.front.end(), [](const FrontSetting* a, const FrontSetting* b) {
    return a->outcome_entropy.mean < b->outcome_entropy.mean;
  });
  for (const auto& r : data.paper) {
    // Only the paper's rows of algorithms the sweep ran (the legend names no other).
    if (std::none_of(data.settings.begin(), data.settings.end(),
                     [&](const FrontSetting& s) { return s.algorithm == r.algorithm; })) {
      continue;
    }
    Item it;
    it.paper = &r;
    it.color = algorithm_color(r.algorithm, 0);
    it.marker = algorithm_marker(r.algorithm);
    it.x = r.outcome_entropy.mean, it.y = r.reward.mean;
    p.entropy.push_back(it);
  }
  return p;
}

const char* kRewardLabel = "final reward [task units]";

}  // namespace

std::string beta_text(double beta) {
  if (!(beta > 0) || beta < 1e4) {
    const int digits = beta >= 1 ? std::max(3, static_cast<int>(std::floor(std::log10(beta))) + 1) : 3;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*g", digits, beta);
    return buf;
  }
  return scientific_label(beta);
}

std::vector<PaperRow> paper_rows(const std::string& task, const std::string& outcome, std::string* table) {
  const std::pair<std::string_view, const char*> tables[] = {{paper_table1_json(), "Table I"},
                                                             {paper_table2_json(), "Table II"}};
  for (const auto& [text, name] : tables) {
    const TablePreset t = TablePreset::parse(nlohmann::json::parse(text), name);
    if (t.base.value("task", "") != task || t.base.value("outcome", "") != outcome) continue;
    std::vector<PaperRow> rows;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      const auto& p = t.rows[i].paper;
      if (!p.is_object() || !p.contains("reward") || !p.contains("outcome_entropy")) continue;
      const nlohmann::json config = t.row_json(i);
      PaperRow r;
      r.label = t.rows[i].label;
      r.algorithm = config.value("algorithm", "");
      if (uses_beta(r.algorithm) && config.contains("beta")) r.beta = config["beta"].get<double>();
      r.reward = {p["reward"][0].get<double>(), p["reward"][1].get<double>()};
      r.outcome_entropy = {p["outcome_entropy"][0].get<double>(), p["outcome_entropy"][1].get<double>()};
      rows.push_back(r);
    }
    if (table) *table = name;
    return rows;
  }
  return {};
}

FrontData load_front(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw InputError("--sweep " + dir.string() + " is not a directory");
  }
  const SweepDirectory sweep(dir);
  if (!std::filesystem::is_regular_file(sweep.plan_file())) {
    throw InputError("--sweep " + dir.string() +
                     " is not a sweep directory (no plan.json; make one with `empowered "
                     "sweep plan`)");
  }
  const SweepPlan plan = sweep.load_plan();
  const auto file = dir / "front.json";
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError("'" + file.string() + "' is missing: run `empowered sweep merge " + dir.string() + "` first");
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(file));
  } catch (const nlohmann::json::exception& e) {
    throw InputError("'" + file.string() + "' is not valid JSON: " + e.what());
  }
  FrontData d = front_data(plan, j, file.string());
  if (d.settings.empty()) {
    throw InputError("'" + file.string() + "' has no finished setting (" + std::to_string(d.done) + " of " +
                     std::to_string(d.points) + " points done): run `empowered sweep run " + dir.string() +
                     "`, then `sweep merge`");
  }
  return d;
}

FrontData front_data(const SweepPlan& plan, const nlohmann::json& j, const std::string& file_name) {
  const std::filesystem::path file(file_name);
  if (!j.is_object() || j.value("format", "") != "empowered-sweep-front" || !j.contains("settings") ||
      !j["settings"].is_array()) {
    throw InputError("'" + file.string() + "' is not a sweep front (format \"empowered-sweep-front\" with settings)");
  }
  FrontData d;
  d.title = plan.title;
  d.points = static_cast<int>(plan.points.size());
  d.done = j.value("done", 0);
  std::string task, outcome;
  bool one_space = true;
  const auto& settings = j["settings"];
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const auto& s = settings[i];
    if (!s.is_object() || !s.contains("ids") || !s["ids"].is_array() || s["ids"].empty() || !s.contains("setting") ||
        !s["setting"].is_object()) {
      throw InputError("'" + file.string() + "': settings[" + std::to_string(i) + "] has no setting or ids");
    }
    const auto id = s["ids"][0];
    if (!id.is_number_unsigned() || id.get<std::uint64_t>() >= plan.points.size()) {
      throw InputError("'" + file.string() + "': settings[" + std::to_string(i) +
                       "] names a point that plan.json does not have (merged from another plan?)");
    }
    const nlohmann::json& config = plan.points[id.get<std::size_t>()].config;
    const std::string t = config.value("task", ""), o = config.value("outcome", "");
    if (task.empty() && outcome.empty()) task = t, outcome = o;
    one_space = one_space && t == task && o == outcome;
    if (!has_mean(s, "reward")) continue;  // no seed finished yet
    FrontSetting f;
    f.algorithm = config.value("algorithm", "");
    if (config.contains("beta") && config["beta"].is_number()) f.beta = config["beta"].get<double>();
    std::string series;
    for (const auto& [k, v] : s["setting"].items()) {
      if (k == "beta" || k == "algorithm") continue;
      series += (series.empty() ? "" : ", ") + k + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
    }
    f.series = series;
    f.reward = mean_std(s, "reward", file, i);
    f.outcome_entropy = mean_std(s, "outcome_entropy", file, i);
    f.outcome_area = mean_std(s, "outcome_area", file, i);
    f.non_dominated = s.value("non_dominated", false);
    f.seeds = s.value("seeds", 0);
    f.seeds_done = s.value("seeds_done", 0);
    for (const auto& x : s["ids"]) {
      if (x.is_number_unsigned() && x.get<std::uint64_t>() < plan.points.size())
        f.ids.push_back(x.get<std::uint64_t>());
    }
    d.settings.push_back(std::move(f));
  }
  d.task = task;
  d.outcome = outcome;
  if (one_space) {
    try {
      const auto t = make_task(task, plan.points.front().config.value("task_options", nlohmann::json::object()));
      for (const auto& s : t->outcome_spaces()) {
        if (s.name != outcome || s.finite) continue;
        d.area_unit = s.dim == 2 ? s.unit + "\u00b2" : s.unit;
      }
    } catch (const InputError&) {
      // an unknown task leaves the unit out
    }
    d.paper = paper_rows(task, outcome, &d.paper_table);
  }
  return d;
}

FigureFile front_figure(const FrontData& data) {
  FigureFile f{"fig_front", {}, static_cast<int>(kWidth), static_cast<int>(kHeight)};
  DrawList& dl = f.draw_list;
  const Font& font = default_font();
  dl.begin_overlay(Rect{0, 0, kWidth, kTop});
  std::string title = data.title.empty() ? "Sweep: reward against outcome diversity" : data.title;
  font.draw(dl, {kWidth * 0.5f, 10}, title, {.size = 22, .align_x = 0.5f});

  const PanelItems items = panel_items(data);
  const std::vector<std::string>& series = items.series;
  const std::vector<const FrontSetting*>& front = items.front;
  const std::string reward_label = kRewardLabel;
  draw_panel(dl, font, Rect{0, kTop, kLeftW, kHeight - kTop}, items.entropy, front, false,
             {"outcome entropy [nats]", reward_label, "Reward against outcome entropy"}, figure_style());
  const std::string area_label =
      "outcome area" + (data.area_unit.empty() ? std::string() : " [" + data.area_unit + "]") + ", log scale";
  AxesLabels area_axes{area_label, reward_label, "Reward against outcome area"};
  area_axes.x_log10 = true;
  draw_panel(dl, font, Rect{kLeftW, kTop, kRightW, kHeight - kTop}, items.area, front, true, area_axes, figure_style());

  // The legend, in a column of its own: it covers no data.
  std::vector<LegendEntry> legend;
  std::vector<std::string> references, others;  // present in the sweep, in registry order
  for (const AlgorithmEntry& e : algorithm_registry()) {
    if (e.uses_beta) continue;
    for (const auto& s : data.settings) {
      if (s.algorithm == e.name) {
        references.push_back(e.name);
        break;
      }
    }
  }
  for (const auto& s : data.settings) {
    if (!s.beta && !algorithm_or_null(s.algorithm) &&
        std::find(others.begin(), others.end(), s.algorithm) == others.end()) {
      others.push_back(s.algorithm);
    }
  }
  const auto marker_entry = [](const std::string& label, const std::string& algorithm, Color c, bool hollow,
                               bool line) {
    LegendEntry e{LegendEntry::Kind::kMarker, label, c, colors::kBlack};
    e.marker = algorithm_marker(algorithm);
    e.hollow = hollow;
    e.line_too = line;
    return e;
  };
  for (const auto& r : references)
    legend.push_back(marker_entry(algorithm_name(r), r, algorithm_color(r, 0), false, false));
  for (const auto& o : others)
    legend.push_back(marker_entry(algorithm_name(o), o, algorithm_color(o, 0), false, false));
  for (std::size_t k = 0; k < series.size(); ++k) {
    std::string label = beta_algorithm() ? beta_algorithm()->label : std::string("beta");
    if (!series[k].empty()) label += ", " + series[k];
    const std::string name = beta_algorithm() ? beta_algorithm()->name : std::string();
    legend.push_back(
        marker_entry(label + " (\u03b2 beside)", name, algorithm_color(name, static_cast<int>(k)), false, true));
  }
  if (!front.empty())
    legend.push_back({LegendEntry::Kind::kLine, "non-dominated settings", kFrontBand.with_alpha(255)});
  if (!data.paper.empty()) {
    legend.push_back(marker_entry("paper, " + data.paper_table + " (hollow)",
                                  beta_algorithm() ? beta_algorithm()->name : "", Color::rgb(0x707070), true, false));
  }
  const Rect column{kLeftW + kRightW, kTop + 40, kWidth - kLeftW - kRightW, kHeight - kTop - 40};
  dl.begin_overlay(Rect{0, 0, kWidth, kHeight});
  draw_legend(dl, font, column, legend, 0);
  const Rect box = legend_rect(font, column, legend, 0);
  int min_seeds = std::numeric_limits<int>::max(), max_seeds = 0;
  for (const auto& s : data.settings) {
    min_seeds = std::min(min_seeds, s.seeds_done);
    max_seeds = std::max(max_seeds, s.seeds_done);
  }
  const std::string seeds =
      min_seeds == max_seeds ? std::to_string(max_seeds) : std::to_string(min_seeds) + "-" + std::to_string(max_seeds);
  std::vector<std::string> notes = {"Error bars: \u00b1 one std over", seeds + " seeds per setting.",
                                    std::to_string(data.done) + " of " + std::to_string(data.points) + " points done."};
  if (!data.paper.empty()) {
    notes.push_back("Paper: its rows' means, hollow,");
    notes.push_back("same shapes; its std not drawn.");
  }
  float y = box.bottom() + 16;
  for (const auto& n : notes) {
    font.draw(dl, {column.x + 10, y}, n, {.size = 14});
    y += 20;
  }
  return f;
}

std::vector<Eigen::Vector2f> draw_front_panel(DrawList& dl, const FrontData& data, const Rect& panel, int ring,
                                              bool paper) {
  PanelItems items = panel_items(data);
  if (!paper) std::erase_if(items.entropy, [](const Item& it) { return it.paper != nullptr; });
  PlotStyle style;
  style.margin_left = 86;
  style.margin_top = 16;
  style.label_text = 14;
  style.tick_text = 12;
  style.margin_right = 14;
  const FrontSetting* r = ring >= 0 && ring < static_cast<int>(data.settings.size())
                              ? &data.settings[static_cast<std::size_t>(ring)]
                              : nullptr;
  const auto at = draw_panel(dl, default_font(), panel, items.entropy, items.front, false,
                             {"outcome entropy [nats]", "final reward", ""}, style, r);
  std::vector<Eigen::Vector2f> markers(data.settings.size(), Eigen::Vector2f::Zero());
  for (std::size_t i = 0; i < items.entropy.size(); ++i) {
    if (items.entropy[i].setting)
      markers[static_cast<std::size_t>(items.entropy[i].setting - data.settings.data())] = at[i];
  }
  return markers;
}

}  // namespace es::ui
