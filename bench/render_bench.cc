// Frame rate of off-screen rendering at 640x480 on the render test scene:
// (a) MuJoCo's bare render loop against (b) our renderer feeding the
// background PNG writer. Goal: (b) >= 0.8 x (a).
//
// Both run batches of kFramesPerIteration frames per benchmark iteration and
// are timed in wall-clock time (UseRealTime): llvmpipe and the PNG encoder
// work on other threads, so the main thread's CPU time would flatter both.
// Report: the "fps" counter (also items_per_second).
//
// llvmpipe's raster thread count (environment variable LP_NUM_THREADS,
// default: one per core) matters on small machines: on 2 cores the PNG worker
// competes with two raster threads, and LP_NUM_THREADS=1 makes (b) faster in
// absolute terms even though (a) gets slightly slower. As the CLI does, this
// program sets LP_NUM_THREADS=1 unless it is already set; run it with
// LP_NUM_THREADS=2 to see the default.
//
// Scene: tests/sim/data/render_scene.xml, found next to this source file;
// override with the environment variable TESTBED_RENDER_BENCH_SCENE.
//
// (c) The real scene, models/scene.xml (three robots, shadows, the floor's
// reflection, 4x anti-aliasing), as `render: {quality: report}` and
// `{quality: fast}` draw it, beside MuJoCo's bare loop on the same model.

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include "mujoco_adapter/mujoco_handles.h"
#include "sim/render/camera_spec.h"
#include "sim/render/frame_sequence_writer.h"
#include "sim/render/image.h"
#include "sim/render/offscreen_gl_context.h"
#include "sim/render/offscreen_renderer.h"
#include "sim/render/overlay.h"
#include "sim/render/png_writer.h"

namespace testbed::sim {
namespace {

// Measure the configuration the CLI runs with (runner/main.cc): one llvmpipe
// raster thread unless the user chose otherwise. Set before any GL context.
const bool kOneRasterThread = [] {
  setenv("LP_NUM_THREADS", "1", /*overwrite=*/0);
  return true;
}();

constexpr int kWidth = 640;   // px
constexpr int kHeight = 480;  // px
// Frames per benchmark iteration: one "clip", long enough that creating and
// finishing the frame writer is amortised as it would be in a real run.
constexpr int kFramesPerIteration = 30;
constexpr char kCamera[] = "front";

std::string ScenePath() {
  if (const char* path = std::getenv("TESTBED_RENDER_BENCH_SCENE")) return path;
  return (std::filesystem::path(__FILE__).parent_path() / ".." / "tests" / "sim" / "data" /
          "render_scene.xml")
      .lexically_normal()
      .string();
}

// The model and a forward-computed state, shared by both benchmarks.
struct Scene {
  MjModelPtr model;
  MjDataPtr data;
};

const Scene& TestScene() {
  static const Scene scene = [] {
    Scene s;
    s.model = LoadModel(ScenePath());
    s.data.reset(mj_makeData(s.model.get()));
    mj_forward(s.model.get(), s.data.get());
    return s;
  }();
  return scene;
}

void ReportFrames(benchmark::State& state) {
  const auto frames = static_cast<double>(state.iterations()) * kFramesPerIteration;
  state.SetItemsProcessed(static_cast<std::int64_t>(frames));
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
}

// MuJoCo alone: update scene, render, read pixels back, with the model's
// own settings, seen from `cam`.
void BareLoop(benchmark::State& state, const Scene& scene, mjvCamera cam) {
  const mjModel* m = scene.model.get();
  OffscreenGlContext gl(16, 16);  // MuJoCo renders into its own FBO
  mjvScene scn;
  mjrContext con;
  mjvOption opt;
  mjv_defaultScene(&scn);
  mjr_defaultContext(&con);
  mjv_defaultOption(&opt);
  mjv_makeScene(m, &scn, 2000);
  mjr_makeContext(m, &con, mjFONTSCALE_100);  // the models' buffers hold 640x480
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  const mjrRect viewport{0, 0, kWidth, kHeight};
  std::vector<unsigned char> rgb(3 * kWidth * kHeight);

  for (auto _ : state) {
    for (int i = 0; i < kFramesPerIteration; ++i) {
      mjv_updateScene(m, scene.data.get(), &opt, nullptr, &cam, mjCAT_ALL, &scn);
      mjr_render(viewport, &scn, &con);
      mjr_readPixels(rgb.data(), nullptr, viewport, &con);
      benchmark::DoNotOptimize(rgb.data());
      benchmark::ClobberMemory();
    }
  }
  ReportFrames(state);
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
}

// (a) What MuJoCo alone costs on the test scene.
void BM_BareMujocoRender(benchmark::State& state) {
  const Scene& scene = TestScene();
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = mj_name2id(scene.model.get(), mjOBJ_CAMERA, kCamera);
  BareLoop(state, scene, cam);
}
BENCHMARK(BM_BareMujocoRender)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

// (b) Our pipeline: OffscreenRenderer::Render (incl. the row flip) and
// FrameSequenceWriter::Push, PNG encoding off-thread; Finish() is inside the
// timed region, so every frame is on disk when an iteration ends.
// Argument: the PNG zlib level; 1 is the default (the figure to compare with
// (a)), 0 (stored, ~900 kB per frame) shows what encoding CPU costs.
void BM_RendererWithFrameWriter(benchmark::State& state) {
  const Scene& scene = TestScene();
  OffscreenRenderer::Options options;
  options.width = kWidth;
  options.height = kHeight;
  OffscreenRenderer renderer(scene.model.get(), options);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("testbed_render_bench_" + std::to_string(::getpid()));
  const CameraSpec camera = NamedCamera{kCamera};
  const Overlay overlay;

  FrameSequenceWriter::Options writer_options;
  writer_options.png_compression_level = static_cast<int>(state.range(0));

  for (auto _ : state) {
    FrameSequenceWriter writer(dir.string(), writer_options);
    for (int i = 0; i < kFramesPerIteration; ++i) {
      Image image;
      renderer.Render(scene.data.get(), camera, overlay, &image);
      writer.Push(std::move(image));
    }
    writer.Finish();
  }
  ReportFrames(state);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_RendererWithFrameWriter)
    ->Arg(kPngCompressionLevel)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

const Scene& RealScene() {
  static const Scene scene = [] {
    Scene s;
    s.model = LoadModel(std::string(TESTBED_MODELS_DIR) + "/scene.xml");
    s.data.reset(mj_makeData(s.model.get()));
    mj_forward(s.model.get(), s.data.get());
    return s;
  }();
  return scene;
}

// The free camera the scenarios' default render block uses.
FreeCamera SceneCamera() {
  FreeCamera camera;
  camera.lookat = {0.0, 0.0, 0.5};
  camera.distance = 2.5;
  camera.azimuth_deg = 135.0;
  camera.elevation_deg = -20.0;
  return camera;
}

// (c) Argument: 0 MuJoCo's bare loop with the model's defaults (the anchor),
// 1 our renderer at `quality: report`, 2 at `quality: fast`.
void BM_RealSceneFrame(benchmark::State& state) {
  const Scene& scene = RealScene();
  const int mode = static_cast<int>(state.range(0));
  OffscreenRenderer::Options options;
  options.width = kWidth;
  options.height = kHeight;
  if (mode == 2) {
    options.shadows = false;
    options.reflections = false;
    options.multisamples = 0;
  }
  OffscreenRenderer renderer(scene.model.get(), options);
  const CameraSpec camera = SceneCamera();
  const Overlay overlay;
  Image image;
  for (auto _ : state) {
    for (int i = 0; i < kFramesPerIteration; ++i) {
      renderer.Render(scene.data.get(), camera, overlay, &image);
      benchmark::DoNotOptimize(image.rgb.data());
    }
  }
  ReportFrames(state);
  const char* what[3] = {"", "scene.xml, quality: report", "scene.xml, quality: fast"};
  state.SetLabel(what[mode]);
}
BENCHMARK(BM_RealSceneFrame)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

// The anchor of (c): MuJoCo alone on scene.xml with the model's settings.
void BM_BareMujocoRealScene(benchmark::State& state) {
  const FreeCamera free = SceneCamera();
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int k = 0; k < 3; ++k) cam.lookat[k] = free.lookat[static_cast<size_t>(k)];
  cam.distance = free.distance;
  cam.azimuth = free.azimuth_deg;
  cam.elevation = free.elevation_deg;
  BareLoop(state, RealScene(), cam);
  state.SetLabel("scene.xml (anchor)");
}
BENCHMARK(BM_BareMujocoRealScene)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace
}  // namespace testbed::sim
