#include "engine/rally/rally.hpp"

#include <set>
#include <sstream>

#include "engine/core/error.hpp"
#include "engine/core/json_options.hpp"
#include "engine/core/limits.hpp"
#include "engine/core/rng.hpp"
#include "engine/tasks/table_tennis/table_tennis_task.hpp"

namespace es {
namespace {

constexpr std::uint64_t kRallySeedOffset = 1ull << 32;

ReturnResult simulate_return(const TableTennisTask& task, const Vec& theta, std::uint64_t seed) {
  const Rollout r = task.rollout(theta, seed, true);
  ReturnResult out;
  const auto* trace = trace_as<TableTennisTrace>(r);
  if (!r.valid || !trace) return out;
  out.hit = trace->hit;
  out.landed = trace->landed;
  out.landing = trace->landing_point.head<2>();
  out.on_table = trace->hit && trace->landed && trace->landing_zone < kZoneNet;
  out.cell = out.on_table ? trace->landing_zone : -1;
  out.flight_time = trace->landed ? trace->landing_time - trace->hit_time : 0.0;
  return out;
}

}  // namespace

RallySettings rally_preset_from_json(const nlohmann::json& j, const std::string& context, RallySettings s) {
  OptionReader r(j, context);
  if (const nlohmann::json* o = r.raw("opponent")) s.opponent = OpponentOptions::from_json(*o, context + ": opponent");
  if (const nlohmann::json* a = r.raw("adaptive")) {
    OptionReader ar(*a, context + ": adaptive");
    s.adaptive.gamma = ar.in_range("gamma", s.adaptive.gamma, 1e-6, 1.0);
    s.adaptive.max_miss_rate = ar.in_range("max_miss_rate", s.adaptive.max_miss_rate, 0.0, 1.0);
    s.adaptive.min_uses_for_miss_rate =
        ar.integer("min_uses_for_miss_rate", s.adaptive.min_uses_for_miss_rate, 1, limits::kMaxRallies);
    ar.finish();
  }
  r.finish();
  return s;
}

nlohmann::json rally_preset_to_json(const RallySettings& s) {
  return {{"opponent", s.opponent.to_json()},
          {"adaptive",
           {{"gamma", s.adaptive.gamma},
            {"max_miss_rate", s.adaptive.max_miss_rate},
            {"min_uses_for_miss_rate", s.adaptive.min_uses_for_miss_rate}}}};
}

RallyResult run_rallies(const SkillLibrary& library, const RallySettings& s, ThreadPool* pool,
                        const std::function<void()>& on_rally) {
  if (s.rallies < 1 || s.rallies > limits::kMaxRallies) {
    throw InputError("rallies must be in [1, " + std::to_string(limits::kMaxRallies) + "] (got " +
                     std::to_string(s.rallies) + ")");
  }
  const std::unique_ptr<Task> owned = library.make_task();
  const auto* task = dynamic_cast<const TableTennisTask*>(owned.get());
  if (!task)
    throw InputError("rallies are played with a table tennis library (this one is for '" + library.task + "')");
  const int N = static_cast<int>(library.size());
  RallyResult res;
  res.screening.resize(static_cast<std::size_t>(N + 1));
  auto theta_of = [&](int i) -> Vec { return i < N ? Vec(library.theta.row(i).transpose()) : library.policy.mean(); };
  auto screen = [&](std::size_t i) {
    res.screening[i] = simulate_return(*task, theta_of(static_cast<int>(i)), mix_seed(s.seed, i));
  };
  if (pool) {
    pool->parallel_for(res.screening.size(), screen);
  } else {
    for (std::size_t i = 0; i < res.screening.size(); ++i) screen(i);
  }
  ChooserSkills skills;
  skills.mean_index = N;
  for (int i = 0; i <= N; ++i) {
    // The mean is the fixed chooser's; random and adaptive draw from the library's samples.
    skills.on_table.push_back(i < N && res.screening[static_cast<std::size_t>(i)].on_table);
    skills.cell.push_back(res.screening[static_cast<std::size_t>(i)].cell);
  }
  std::unique_ptr<SkillChooser> chooser = make_chooser(s.chooser, skills, s.adaptive);
  Opponent opponent(s.opponent);
  Rng rng(mix_seed(s.seed, 0xc0ffee));
  std::set<int> played;
  int on_table = 0, reached = 0, won = 0;
  for (int r = 0; r < s.rallies; ++r) {
    RallyRecord rec;
    rec.rally = r;
    rec.skill = chooser->choose(rng);
    rec.cell = chooser->last_cell();
    rec.prediction = opponent.predict();
    rec.ball =
        simulate_return(*task, theta_of(rec.skill), mix_seed(s.seed, kRallySeedOffset + static_cast<std::uint64_t>(r)));
    rec.opponent_at = opponent.position_at(rec.prediction, rec.ball.flight_time);
    rec.reached = rec.ball.landed && opponent.reaches(rec.prediction, rec.ball.flight_time, rec.ball.landing);
    rec.won = rec.ball.on_table && !rec.reached;
    if (rec.ball.on_table) opponent.observe(rec.ball.landing);
    chooser->observe(rec.skill, rec.ball.on_table, rec.won);
    played.insert(rec.skill);
    on_table += rec.ball.on_table;
    reached += rec.reached;
    won += rec.won;
    res.log.push_back(rec);
    if (on_rally) on_rally();
  }
  RallySummary& sum = res.summary;
  sum.rallies = s.rallies;
  sum.on_table = static_cast<double>(on_table) / s.rallies;
  sum.reached = static_cast<double>(reached) / s.rallies;
  sum.won = static_cast<double>(won) / s.rallies;
  sum.skills = N;
  for (int i = 0; i < N; ++i) sum.skills_on_table += skills.on_table[static_cast<std::size_t>(i)];
  sum.distinct_skills_played = static_cast<int>(played.size());
  return res;
}

nlohmann::json rally_summary_json(const RallyResult& r, const SkillLibrary& library, const RallySettings& s) {
  const RallySummary& m = r.summary;
  return {{"library",
           {{"source", library.source},
            {"algorithm", library.algorithm},
            {"beta", library.beta},
            {"skills", m.skills},
            {"skills_on_table", m.skills_on_table}}},
          {"chooser", chooser_name(s.chooser)},
          {"opponent", s.opponent.to_json()},
          {"seed", s.seed},
          {"rallies", m.rallies},
          {"on_table", m.on_table},
          {"reached", m.reached},
          {"won", m.won},
          {"distinct_skills_played", m.distinct_skills_played}};
}

std::string rally_log_csv(const RallyResult& r) {
  std::ostringstream ss;
  ss.precision(17);
  ss << "rally,skill,cell,landed,on_table,landing_x,landing_y,flight_time,prediction_x,prediction_y,opponent_x,"
        "opponent_y,reached,won\n";
  for (const RallyRecord& x : r.log) {
    ss << x.rally << ',' << x.skill << ',' << x.cell << ',' << x.ball.landed << ',' << x.ball.on_table << ','
       << x.ball.landing.x() << ',' << x.ball.landing.y() << ',' << x.ball.flight_time << ',' << x.prediction.x() << ','
       << x.prediction.y() << ',' << x.opponent_at.x() << ',' << x.opponent_at.y() << ',' << x.reached << ',' << x.won
       << '\n';
  }
  return ss.str();
}

}  // namespace es
