// End to end: a tiny run written by the engine, read back, exported as every view and as the
// figure set; and the errors the export command reports. No goldens here (the numbers belong
// to the learning code), only that each view draws something and files appear whole.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/learning/experiment.hpp"
#include "engine/tasks/reacher/reacher_trace.hpp"
#include "tests/ui/test_renderer.hpp"
#include "ui/data/run_data.hpp"
#include "ui/data/scenes.hpp"
#include "ui/export/figures.hpp"
#include "ui/export/png.hpp"
#include "ui/export/png_sequence.hpp"
#include "ui/export/view_export.hpp"
#include "ui/scenes/puck_pictures.hpp"
#include "ui/scenes/reacher_pictures.hpp"

namespace es::ui {
namespace {
namespace fs = std::filesystem;

fs::path tiny_run(const std::string& task, const std::string& algorithm) {
  const fs::path dir = fs::path(ES_TEST_OUTPUT_DIR) / ("run_" + task + "_" + algorithm);
  ExperimentConfig c = ExperimentConfig::for_task(task);
  c.algorithm = algorithm;
  c.iterations = 3;
  c.samples = 16;
  c.trials = 2;
  c.threads = 1;
  c.update.beta = algorithm == "empowered" ? 1000 : 0;
  write_run_directory(run_experiment(c, {}), dir.string());
  return dir;
}

// Fraction of coloured pixels (channels spread by more than 60): the data's series colours, not
// the white background, the grey frame, the black axes and text.
double data_ink(const Image& img) {
  long n = 0;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    const int hi = std::max({img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]});
    const int lo = std::min({img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]});
    n += hi - lo > 60;
  }
  return static_cast<double>(n) / (img.width * img.height);
}

// The same run with every sample and curve row removed: what a view draws without data.
RunData without_data(RunData run) {
  for (auto& t : run.trials) {
    t.theta.resize(0, t.theta.cols());
    t.outcome.resize(0, t.outcome.cols());
    t.reward.resize(0);
    t.update.reset();
  }
  run.curve_rows.clear();
  return run;
}

// The data changes a visible part of the picture: compared with the same view of the run emptied
// of its samples and curves (frame, axes, table, legend alone), at least 0.5 % of the pixels
// differ. A view that refuses an empty run must draw that much in the data's colours.
void expect_data_drawn(const Image& img, const RunData& run, const ExportRequest& r, const std::string& view) {
  std::optional<Image> empty;
  try {
    empty = testing::renderer().render(build_view(without_data(run), r), r.width, r.height);
  } catch (const InputError&) {
  }
  double drawn = 0;
  if (empty) {
    ASSERT_EQ(empty->rgba.size(), img.rgba.size());
    long n = 0;
    for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(img.rgba[i + c]) - int(empty->rgba[i + c])));
      n += d > 30;
    }
    drawn = static_cast<double>(n) / (img.width * img.height);
  } else {
    drawn = data_ink(img);
  }
  EXPECT_GT(drawn, 0.005) << view << (empty ? ": pixels the data changed" : ": data ink");
}

TEST(Export, EveryReacherViewOfARunDraws) {
  const RunData run = load_run(tiny_run("reacher", "empowered"));
  ASSERT_EQ(run.trials.size(), 2u);
  ASSERT_TRUE(run.trials[0].update.has_value());
  EXPECT_EQ(run.trials[0].update->centers.rows(), run.trials[0].update->mu.size());
  // Replaying the stored parameters gives the stored outcomes (the middle joint).
  const ReacherSceneData scene = reacher_scene(run, 1);
  ASSERT_EQ(scene.samples.size(), 16u);
  const auto& mid = scene.samples[3].joints.back()[3];
  EXPECT_NEAR(mid.x(), run.trials[1].outcome(3, 0), 1e-9);
  EXPECT_NEAR(mid.y(), run.trials[1].outcome(3, 1), 1e-9);
  for (const char* view : {"reacher", "outcomes", "curves"}) {
    ExportRequest r;
    r.view = parse_view(view);
    r.width = 640;
    r.height = 360;
    const fs::path out = fs::path(ES_TEST_OUTPUT_DIR) / (std::string("export_") + view + ".png");
    export_view(testing::renderer(), run, r, out);
    const Image img = read_png(out);
    EXPECT_EQ(img.width, 640);
    expect_data_drawn(img, run, r, view);
  }
}

TEST(Export, FigureSetForTwoRuns) {
  std::vector<RunData> runs{load_run(tiny_run("reacher", "reps")), load_run(tiny_run("reacher", "empowered"))};
  const fs::path dir = fs::path(ES_TEST_OUTPUT_DIR) / "figures";
  const auto written = write_figures(testing::renderer(), runs, dir);
  ASSERT_EQ(written.size(), 3u);
  for (const char* name : {"fig1_curves.png", "fig2_final_arms.png", "fig3_outcomes.png"}) {
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  }
  EXPECT_EQ(read_png(dir / "fig2_final_arms.png").width, 1440);  // two panels side by side
}

TEST(Export, TableTennisViewsOfARunDraw) {
  const RunData run = load_run(tiny_run("table-tennis", "empowered"));
  for (const char* view : {"table-tennis", "table-top", "outcomes"}) {
    ExportRequest r;
    r.view = parse_view(view);
    r.width = 640;
    r.height = 360;
    const Image img = testing::renderer().render(build_view(run, r), r.width, r.height);
    expect_data_drawn(img, run, r, view);
  }
  const auto figures = build_figures({run});
  ASSERT_EQ(figures.size(), 4u);
  EXPECT_EQ(figures[1].name, "fig6_ball_paths");
}

// The third task's pictures come from its registration alone (ui/scenes/puck_pictures.cpp): its
// view is the export default for its runs, and its figure set is Figs. 9-11.
TEST(Export, PuckViewsAndFiguresComeFromItsRegistration) {
  const RunData run = load_run(tiny_run("puck", "empowered"));
  EXPECT_EQ(default_view(run.task), "puck");
  for (const char* view : {"puck", "outcomes"}) {
    ExportRequest r;
    r.view = parse_view(view);
    r.width = 640;
    r.height = 360;
    const Image img = testing::renderer().render(build_view(run, r), r.width, r.height);
    expect_data_drawn(img, run, r, view);
  }
  const PuckSceneData scene = puck_scene(run, 0);
  ASSERT_EQ(scene.samples.size(), 16u);
  for (Eigen::Index i = 0; i < run.trials[0].outcome.rows(); ++i) {  // replay = the stored outcomes
    EXPECT_NEAR(scene.samples[static_cast<std::size_t>(i)].puck.back().x(), run.trials[0].outcome(i, 0), 1e-9);
  }
  const auto figures = build_figures({run});
  ASSERT_EQ(figures.size(), 3u);
  EXPECT_EQ(figures[0].name, "fig9_curves");
  EXPECT_EQ(figures[1].name, "fig10_puck_paths");
  ExportRequest r;
  r.view = "table-top";
  EXPECT_THROW(build_view(run, r), InputError);  // another task's view
}

TEST(Export, ClearErrors) {
  EXPECT_THROW(load_run(fs::path(ES_TEST_OUTPUT_DIR) / "no_such_run"), InputError);
  EXPECT_THROW(parse_view("sideways"), InputError);
  for (const char* s : {"1280", "1280x", "x720", "0x720", "1280x720x3", "99999x720", "axb"}) {
    EXPECT_THROW(parse_size(s), InputError) << s;
  }
  EXPECT_EQ(parse_size("1280x720"), std::make_pair(1280, 720));
  const RunData run = load_run(tiny_run("reacher", "reps"));
  ExportRequest r;
  r.view = "table-tennis";
  EXPECT_THROW(build_view(run, r), InputError);  // a reacher run has no table tennis traces
  r.view = "reacher";
  r.trial = 7;
  EXPECT_THROW(build_view(run, r), InputError);
  r.trial = 0;
  r.iteration = 3;
  EXPECT_THROW(build_view(run, r), InputError);  // beyond the run's 3 iterations: never kept
}

// A write that fails keeps the file that was there and leaves no temporary beside it: when the
// encoding fails, and when the finished file cannot be moved into place.
TEST(Export, AFailedWriteKeepsTheOldFileAndLeavesNoTemporary) {
  const fs::path dir = fs::path(ES_TEST_OUTPUT_DIR) / "atomic_write";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Image good;
  good.width = good.height = 4;
  good.rgba.assign(64, 200);
  const fs::path target = dir / "frame.png";
  write_png(target, good);
  const std::string before = read_file(target);

  Image broken = good;
  broken.rgba.resize(10);  // pixels that do not match the size
  EXPECT_ANY_THROW(write_png(target, broken));
  EXPECT_EQ(read_file(target), before);

  const fs::path busy = dir / "busy.png";  // a non-empty directory: the rename fails
  fs::create_directories(busy / "inside");
  EXPECT_ANY_THROW(write_png(busy, good));
  EXPECT_TRUE(fs::is_directory(busy / "inside"));

  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_NE(e.path().filename().string().front(), '.') << "temporary left: " << e.path();
    ++files;
  }
  EXPECT_EQ(files, 2);  // frame.png and busy.png
  EXPECT_EQ(read_png(target).rgba, good.rgba);
}

// PNG writing is lossless whatever the pixels: noise (every filter's worst case), alpha included,
// odd sizes, read back by another decoder (stb_image) to the byte.
TEST(Export, PngEncodingIsLosslessOnNoiseAndOddSizes) {
  std::uint32_t state = 12345;
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{3, 7}, std::pair{641, 19}}) {
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
    for (auto& b : img.rgba) {
      state = state * 1664525u + 1013904223u;
      b = static_cast<unsigned char>(state >> 24);
    }
    const fs::path path = fs::path(ES_TEST_OUTPUT_DIR) / ("noise_" + std::to_string(w) + ".png");
    write_png(path, img);
    const Image back = read_png(path);
    EXPECT_EQ(back.width, w);
    EXPECT_EQ(back.height, h);
    EXPECT_EQ(back.rgba, img.rgba) << w << "x" << h;
  }
}

// The scanlines in a PNG's IDAT chunks, inflated by zlib (which checks the stream's Adler-32, as
// libpng does; stb_image does not); empty if zlib refuses them.
std::string inflated_idat(const std::string& png) {
  std::string idat;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const auto byte = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(png[i])); };
    const std::uint32_t n = byte(at) << 24 | byte(at + 1) << 16 | byte(at + 2) << 8 | byte(at + 3);
    if (png.compare(at + 4, 4, "IDAT") == 0) idat += png.substr(at + 8, n);
    at += 12 + n;
  }
  std::string raw(64 << 20, '\0');
  uLongf size = raw.size();
  if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &size, reinterpret_cast<const Bytef*>(idat.data()),
                 idat.size()) != Z_OK) {
    return {};
  }
  raw.resize(size);
  return raw;
}

// Frames at the export's size, opaque (written as RGB) and with one translucent pixel in the last
// row (found after the RGB rows were packed: written as RGBA), read back by stb_image to the byte
// and inflated by zlib (igzip's stream and its Adler-32 are standard); and one of noise only,
// whose deflated stream is larger than the room igzip is first given.
TEST(Export, PngEncodingIsLosslessOnLargeFrames) {
  Image img;
  img.width = 1280;
  img.height = 720;
  img.rgba.resize(static_cast<std::size_t>(img.width) * img.height * 4);
  std::uint32_t state = 777;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      state = state * 1664525u + 1013904223u;
      // Flat colour with lines and a band of noise: long matches and literals in every strip.
      const bool noisy = (y % 97) < 3 || (x % 211) == 0;
      p[0] = noisy ? static_cast<std::uint8_t>(state >> 24) : 250;
      p[1] = static_cast<std::uint8_t>(noisy ? state >> 16 : y);
      p[2] = static_cast<std::uint8_t>(noisy ? state >> 8 : x);
      p[3] = 255;
    }
  }
  for (const bool translucent : {false, true}) {
    if (translucent) img.pixel(img.width - 1, img.height - 1)[3] = 128;
    const std::string png = encode_png(img);
    ASSERT_GT(png.size(), 26u);
    EXPECT_EQ(static_cast<int>(png[25]), translucent ? 6 : 2);  // IHDR colour type: RGBA, RGB
    const std::size_t row_bytes = 1 + static_cast<std::size_t>(img.width) * (translucent ? 4 : 3);
    EXPECT_EQ(inflated_idat(png).size(), row_bytes * img.height) << "zlib's inflate and its Adler-32 check";
    const fs::path path =
        fs::path(ES_TEST_OUTPUT_DIR) / (std::string("large_") + (translucent ? "rgba" : "rgb") + ".png");
    write_png(path, img);
    EXPECT_EQ(read_png(path).rgba, img.rgba) << (translucent ? "RGBA" : "RGB");
  }
  for (std::size_t i = 0; i < img.rgba.size(); ++i) {
    state = state * 1664525u + 1013904223u;
    img.rgba[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(state >> 24);
  }
  const std::string png = encode_png(img);
  EXPECT_GT(png.size(), img.rgba.size() / 2);  // incompressible
  EXPECT_EQ(inflated_idat(png).size(), (1 + static_cast<std::size_t>(img.width) * 3) * img.height);
  const fs::path path = fs::path(ES_TEST_OUTPUT_DIR) / "large_noise.png";
  write_png(path, img);
  EXPECT_EQ(read_png(path).rgba, img.rgba) << "noise";
}

// Rows are packed four pixels at a time and the rest one by one: a translucent pixel among the
// last ones of a row (643 = 4 x 160 + 3) makes the image RGBA as surely as one among the first.
TEST(Export, PngEncodingFindsATranslucentPixelAnywhereInARow) {
  for (const int x : {0, 639, 640, 642}) {
    Image img;
    img.width = 643;
    img.height = 3;
    img.rgba.assign(static_cast<std::size_t>(img.width) * img.height * 4, 200);
    for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    img.pixel(x, 1)[3] = 7;
    const std::string png = encode_png(img);
    EXPECT_EQ(static_cast<int>(png[25]), 6) << "RGBA, for the pixel at x = " << x;
    const fs::path path = fs::path(ES_TEST_OUTPUT_DIR) / ("translucent_" + std::to_string(x) + ".png");
    write_png(path, img);
    EXPECT_EQ(read_png(path).rgba, img.rgba) << x;
  }
}

// Frames written while the next one is made: each file whole, and a write that failed is reported
// by the next call (write or finish), never lost.
TEST(Export, PngSequenceWriterWritesEachFileAndReportsAFailedOne) {
  const fs::path dir = fs::path(ES_TEST_OUTPUT_DIR) / "sequence";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<Image> frames;
  for (int k = 0; k < 3; ++k) {
    Image img;
    img.width = 17;
    img.height = 5;
    img.rgba.assign(static_cast<std::size_t>(img.width) * img.height * 4, static_cast<std::uint8_t>(40 * k));
    frames.push_back(img);
  }
  {
    PngSequenceWriter writer;
    for (int k = 0; k < 3; ++k) writer.write(dir / ("f" + std::to_string(k) + ".png"), frames[k]);
    writer.finish();
  }
  for (int k = 0; k < 3; ++k) EXPECT_EQ(read_png(dir / ("f" + std::to_string(k) + ".png")).rgba, frames[k].rgba);

  write_file_atomically(dir / "not_a_directory", "x");
  PngSequenceWriter writer;
  writer.write(dir / "not_a_directory" / "f.png", frames[0]);
  EXPECT_THROW(writer.write(dir / "f3.png", frames[1]), std::runtime_error);
  writer.write(dir / "not_a_directory" / "g.png", frames[0]);
  EXPECT_THROW(writer.finish(), std::runtime_error);
}

// The samples simulated again for a picture run on every core, each in its own slot: the traces
// are those of the rollouts one after another, sample for sample.
TEST(Export, TracesSimulatedOnSeveralThreadsAreTheSerialOnes) {
  const RunData run = load_run(tiny_run("reacher", "reps"));
  const std::vector<ReacherTrace> traces = simulate_traces<ReacherTrace>(run, 1, -1, "reacher");
  const TrialSamples& ts = trial_samples(run, 1, -1);
  ASSERT_EQ(traces.size(), static_cast<std::size_t>(ts.theta.rows()));
  EXPECT_GE(trace_threads(traces.size()), 1u);
  EXPECT_LE(trace_threads(3), 3u);
  const auto task = task_for_run(run);
  for (Eigen::Index i = 0; i < ts.theta.rows(); ++i) {
    const Rollout r = task->rollout(ts.theta.row(i).transpose(),
                                    rollout_seed(run, ts.trial, ts.iteration, static_cast<int>(i)), true);
    const ReacherTrace* serial = trace_as<ReacherTrace>(r);
    ASSERT_NE(serial, nullptr);
    ASSERT_EQ(traces[i].joints.size(), serial->joints.size()) << i;
    for (std::size_t k = 0; k < serial->joints.size(); ++k) EXPECT_EQ(traces[i].joints[k], serial->joints[k]) << i;
  }
  EXPECT_THROW(simulate_traces<ReacherTrace>(load_run(tiny_run("puck", "reps")), 0, -1, "reacher"), InputError);
}

// A process that may start no more threads still gets its pictures: the pool falls back to the
// calling thread (the refusal is not an error the user sees) and every rollout is still run.
TEST(Export, TracesFallBackToTheCallingThreadWhereNoWorkerStarts) {
  const ThreadFactory refuse = [](std::function<void()>) -> std::thread {
    throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again), "refused");
  };
  const auto pool = trace_pool(8, refuse);
  ASSERT_NE(pool, nullptr);
  EXPECT_EQ(pool->size(), 1u);
  std::vector<int> ran(8, 0);
  pool->parallel_for(ran.size(), [&](std::size_t i) { ran[i] += 1; });
  EXPECT_EQ(ran, std::vector<int>(8, 1));
  if (trace_threads(8) > 1) {
    EXPECT_EQ(trace_pool(8)->size(), trace_threads(8));
  }
}

// export --frames: one frame per kept iteration (the last 1, every 3rd), numbered from 0 for a
// video encoder, each the picture `export --iteration I` gives; an iteration not kept is refused.
TEST(Export, FramesOfEveryKeptIteration) {
  const fs::path dir = fs::path(ES_TEST_OUTPUT_DIR) / "run_frames";
  ExperimentConfig c = ExperimentConfig::for_task("reacher");
  c.algorithm = "reps";
  c.iterations = 7;
  c.samples = 8;
  c.trials = 1;
  c.threads = 1;
  ExperimentHooks hooks;
  hooks.keep_last = 1;
  hooks.record_every = 3;
  write_run_directory(run_experiment(c, hooks), dir.string());
  const RunData run = load_run(dir);
  EXPECT_EQ(run.sample_iterations(0), (std::vector<int>{0, 3, 6}));

  ExportRequest r;
  r.view = "reacher";
  r.width = 320;
  r.height = 200;
  const fs::path out = fs::path(ES_TEST_OUTPUT_DIR) / "frames";
  EXPECT_EQ(export_frames(testing::renderer(), run, r, out), (std::vector<int>{0, 3, 6}));
  EXPECT_EQ(read_file(out / "frames.csv"), "frame,iteration\n0,0\n1,3\n2,6\n");
  for (const auto& [frame, iteration] : {std::pair{0, 0}, std::pair{1, 3}, std::pair{2, 6}}) {
    ExportRequest one = r;
    one.iteration = iteration;
    const Image expected = testing::renderer().render(build_view(run, one), r.width, r.height);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", frame);
    EXPECT_EQ(read_png(out / name).rgba, expected.rgba) << name;
  }
  EXPECT_NE(read_png(out / "frame_00000.png").rgba, read_png(out / "frame_00002.png").rgba);
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++files;
  EXPECT_EQ(files, 4);

  r.iteration = 4;
  EXPECT_THROW(build_view(run, r), InputError);
  r.view = "curves";
  r.iteration = -1;
  EXPECT_THROW(export_frames(testing::renderer(), run, r, out), InputError);
}

}  // namespace
}  // namespace es::ui
