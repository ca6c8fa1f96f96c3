// `empowered bench`, render section: headless (OSMesa/llvmpipe) frames per second at 1280x720
// for the reacher scene (Fig. 2 overlay) and the table tennis scene (Fig. 6) with 50 samples
// each, the share of an exported frame spent reading it back, encoding and writing the PNG, and
// a sequence of exported frames (`export --frames`) per frame.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/bench/bench.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/rng.hpp"
#include "engine/tasks/task_registry.hpp"
#include "ui/export/offscreen_renderer.hpp"
#include "ui/export/png.hpp"
#include "ui/export/png_sequence.hpp"
#include "ui/views/reacher_view.hpp"
#include "ui/views/table_tennis_view.hpp"

namespace es::app::bench {
namespace {

constexpr int kW = 1280, kH = 720, kSamples = 50;

// Traces of 50 samples of the task's initial policy (the physics is not part of the timing).
template <class Trace>
std::vector<Trace> traces(const std::string& task_name) {
  const auto task = make_task(task_name, nlohmann::json::object());
  Rng rng(1);
  const Mat theta = task->initial_policy().sample(rng, kSamples);
  std::vector<Trace> out;
  for (Eigen::Index i = 0; i < theta.rows(); ++i) {
    out.push_back(std::any_cast<const Trace&>(
        task->rollout(theta.row(i).transpose(), static_cast<std::uint64_t>(i), true).trace));
  }
  return out;
}

void report(std::ostream& out, const char* scene, ui::OffscreenRenderer& r, const std::function<ui::DrawList()>& build,
            const BenchOptions& o, BenchFigures& f) {
  const double frame = seconds_per_call(
      [&] {
        const ui::DrawList dl = build();
        r.draw(dl, kW, kH);
        r.finish();
      },
      o.min_seconds);
  ui::Image img;
  const double readback = seconds_per_call([&] { img = r.read_back(); }, o.min_seconds);
  std::string png;
  const double encode = seconds_per_call([&] { png = ui::encode_png(img); }, o.min_seconds);
  // Files go to a scratch directory (removed afterwards), written as export writes them:
  // atomically, flushed to disk.
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("es-bench-frames-" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);
  const double write = seconds_per_call([&] { write_file_atomically(scratch / "frame.png", png); }, o.min_seconds);
  const std::size_t png_bytes = png.size();
  const double exported = frame + readback + encode + write;
  // A sequence of exported frames as `export --frames` writes them: each PNG encoded and written
  // on a second thread while the next frame renders (ui::PngSequenceWriter); per frame, in
  // steady state.
  double sequence = 0;
  {
    ui::PngSequenceWriter writer;
    int k = 0;
    sequence = seconds_per_call(
        [&] {
          const ui::DrawList dl = build();
          r.draw(dl, kW, kH);
          r.finish();
          writer.write(scratch / ("frame_" + std::to_string(k++ % 4) + ".png"), r.read_back());
        },
        o.min_seconds);
    writer.finish();
  }
  std::filesystem::remove_all(scratch);
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "render %-13s %4dx%d, %d samples: %7.2f ms/frame = %6.1f fps; readback %.2f ms + PNG %.1f ms "
                "(%.0f kB) + write %.1f ms = %.0f%% of an exported frame (%.1f ms, %.2fx the render)\n",
                scene, kW, kH, kSamples, 1e3 * frame, 1.0 / frame, 1e3 * readback, 1e3 * encode, png_bytes / 1e3,
                1e3 * write, 100.0 * (readback + encode + write) / exported, 1e3 * exported, exported / frame);
  out << buf;
  std::snprintf(buf, sizeof buf,
                "render %-13s a sequence of exported frames (PNG encoded while the next renders): %.1f ms per "
                "frame, %.2fx the render\n",
                scene, 1e3 * sequence, sequence / frame);
  out << buf;
  std::string name(scene);
  std::replace(name.begin(), name.end(), '-', '_');
  f.add("render.frame_ms." + name, 1e3 * frame);
  f.add("render.fps." + name, 1.0 / frame);
  f.add("render.readback_ms." + name, 1e3 * readback);
  f.add("render.png_ms." + name, 1e3 * encode);
  f.add("render.write_ms." + name, 1e3 * write);
  f.add("render.export_share." + name, (readback + encode + write) / exported);
  f.add("render.export_ratio." + name, exported / frame);
  f.add("render.png_kb." + name, png_bytes / 1e3);
  f.add("render.sequence_frame_ms." + name, 1e3 * sequence);
  f.add("render.sequence_ratio." + name, sequence / frame);
}

}  // namespace

void render_section(std::ostream& out, const BenchOptions& o, BenchFigures& f) {
  ui::OffscreenRenderer renderer;
  out << "render: " << renderer.info().renderer << ", " << renderer.info().version << "\n";
  const ui::Rect frame{0, 0, kW, kH};

  ui::ReacherSceneData reacher;
  reacher.samples = traces<ReacherTrace>("reacher");
  reacher.animated = 0;
  reacher.step = 50;
  reacher.title = "reacher, 50 samples";
  report(
      out, "reacher", renderer,
      [&] {
        ui::DrawList dl;
        ui::ReacherView::draw(dl, reacher, ui::ReacherView::default_camera(reacher, frame), frame);
        return dl;
      },
      o, f);

  ui::TableTennisSceneData tt;
  tt.samples = traces<TableTennisTrace>("table-tennis");
  tt.title = "table tennis, 50 samples";
  const auto table_tennis = [&] {
    ui::DrawList dl;
    ui::TableTennisView::draw(dl, tt, ui::TableTennisView::default_camera(frame), frame);
    return dl;
  };
  report(out, "table-tennis", renderer, table_tennis, o, f);
  out << "render: 2-D views 1 sample (antialiased in the shaders), 3-D views " << renderer.target().samples()
      << "x MSAA (export's default, the live window's)\n";
  // `figures` draws the 3-D scene with multisampling (print quality): its cost, same run.
  ui::OffscreenRenderer print(ui::OffscreenRenderer::kPrintSamples);
  report(out, "table-tennis-print", print, table_tennis, o, f);
  out << "render: table-tennis-print: " << print.target().samples() << "x MSAA (`figures`)\n";
}

}  // namespace es::app::bench
