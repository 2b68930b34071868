// Off-screen rendering, overlays, PNG I/O and the background frame writer.
//
// Geometry used throughout (tests/sim/data/render_scene.xml): camera "front"
// sits at (0, -3, 0.5) looking along +y with +z up and MuJoCo's default 45°
// vertical field of view, so a world point (x, y, z) projects to
//   column = W/2 + f * x / (y + 3),   row = H/2 - f * (z - 0.5) / (y + 3),
// with f = (H/2) / tan(22.5°) pixels.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include "mujoco_adapter/mujoco_handles.h"
#include "sim/render/camera_spec.h"
#include "sim/render/frame_sequence_writer.h"
#include "sim/render/image.h"
#include "sim/render/offscreen_renderer.h"
#include "sim/render/overlay.h"
#include "sim/render/png_writer.h"
#include "tests/mujoco_test_fixture.h"

namespace testbed::sim {
namespace {

namespace fs = std::filesystem;

// gtest-only substring check (the test binary does not link gmock).
::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

const std::string kScenePath = std::string(TESTBED_TEST_DATA_DIR) + "/render_scene.xml";

// Variance of 8-bit luma over the frame. A blank frame (one clear colour) has
// variance 0, and rasterisation never dithers, so a uniform frame stays
// exactly 0. The test scene puts objects with ~100 levels of contrast against
// the background on well over 10% of the frame: variance >= 0.1 * 0.9 * 100²
// = 900 (measured: ~2200-2950 for the views used here). 100 sits an order of
// magnitude below that and far above 0.
constexpr double kMinNonBlankLumaVariance = 100.0;

// Half-width of the band around a projected overlay within which all changed
// pixels must lie: the 3 px line covers ±1.5 px, multisampling blends one
// more pixel on each side, and the projection is computed to well under 1 px.
constexpr int kOverlayBandPx = 4;

double LumaVariance(const Image& image) {
  double sum = 0.0;
  double sum_sq = 0.0;
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  for (std::size_t i = 0; i < n; ++i) {
    const double y =
        0.299 * image.rgb[3 * i] + 0.587 * image.rgb[3 * i + 1] + 0.114 * image.rgb[3 * i + 2];
    sum += y;
    sum_sq += y * y;
  }
  const double mean = sum / static_cast<double>(n);
  return sum_sq / static_cast<double>(n) - mean * mean;
}

// Bounding box and count of the pixels where two same-sized images differ.
struct DiffBox {
  int count = 0;
  int min_x = 1 << 30, max_x = -1, min_y = 1 << 30, max_y = -1;
};

DiffBox Diff(const Image& a, const Image& b) {
  DiffBox box;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::size_t o = a.Offset(x, y);
      if (a.rgb[o] != b.rgb[o] || a.rgb[o + 1] != b.rgb[o + 1] || a.rgb[o + 2] != b.rgb[o + 2]) {
        ++box.count;
        box.min_x = std::min(box.min_x, x);
        box.max_x = std::max(box.max_x, x);
        box.min_y = std::min(box.min_y, y);
        box.max_y = std::max(box.max_y, y);
      }
    }
  }
  return box;
}

// Mean row of the pixels for which `match(r, g, b)` holds; -1 if none.
template <typename Match>
double MeanRowOf(const Image& image, Match match, int* count) {
  double rows = 0.0;
  *count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::size_t o = image.Offset(x, y);
      if (match(image.rgb[o], image.rgb[o + 1], image.rgb[o + 2])) {
        rows += y;
        ++*count;
      }
    }
  }
  return *count > 0 ? rows / *count : -1.0;
}

// Pixel coordinates (column, row) of a world point seen by camera "front".
std::array<double, 2> ProjectFront(const std::array<double, 3>& p, int width, int height) {
  const double f = 0.5 * height / std::tan(22.5 * std::numbers::pi / 180.0);
  const double depth = p[1] + 3.0;
  return {0.5 * width + f * p[0] / depth, 0.5 * height - f * (p[2] - 0.5) / depth};
}

// A per-test scratch directory under the system temp dir, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("testbed_render_test_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::vector<std::string> FileNames(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string FileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Deterministic synthetic picture, different for each `seed`.
Image Gradient(int width, int height, int seed) {
  Image image{width, height,
              std::vector<std::uint8_t>(3 * static_cast<std::size_t>(width) * height)};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t o = image.Offset(x, y);
      image.rgb[o] = static_cast<std::uint8_t>(x * 7 + seed);
      image.rgb[o + 1] = static_cast<std::uint8_t>(y * 5 + 3 * seed);
      image.rgb[o + 2] = static_cast<std::uint8_t>((x ^ y) + 11 * seed);
    }
  }
  return image;
}

class RenderTest : public testbed::testing::MujocoTest {
 protected:
  static void SetUpTestSuite() {
    model_ = LoadModel(kScenePath).release();
    data_ = mj_makeData(model_);
    mj_forward(model_, data_);  // kinematics and the rangefinder reading
  }
  static void TearDownTestSuite() {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }

  static Image RenderFront(OffscreenRenderer& renderer, const Overlay& overlay = {}) {
    Image image;
    renderer.Render(data_, NamedCamera{"front"}, overlay, &image);
    return image;
  }

  static mjModel* model_;
  static mjData* data_;
};

mjModel* RenderTest::model_ = nullptr;
mjData* RenderTest::data_ = nullptr;

TEST_F(RenderTest, FrameIsNotBlank) {
  OffscreenRenderer renderer(model_, {});
  const Image front = RenderFront(renderer);
  EXPECT_GT(LumaVariance(front), kMinNonBlankLumaVariance);

  Image free_view;
  renderer.Render(data_, FreeCamera{.lookat = {0, 0, 0.2}, .distance = 3.0}, {}, &free_view);
  EXPECT_GT(LumaVariance(free_view), kMinNonBlankLumaVariance);
}

TEST_F(RenderTest, FrameHasRequestedSize) {
  {
    OffscreenRenderer renderer(model_, {});
    const Image image = RenderFront(renderer);
    EXPECT_EQ(image.width, 640);
    EXPECT_EQ(image.height, 480);
    EXPECT_EQ(image.rgb.size(), 640u * 480u * 3u);
  }
  // Larger than the model's 640x480 off-screen buffer: must not be cropped,
  // i.e. the far bottom-right corner shows the grey floor, not the black a
  // read outside the buffer would give.
  ASSERT_LT(model_->vis.global.offwidth, 1000);
  ASSERT_LT(model_->vis.global.offheight, 700);
  OffscreenRenderer::Options big;
  big.width = 1000;
  big.height = 700;
  OffscreenRenderer renderer(model_, big);
  const Image image = RenderFront(renderer);
  ASSERT_EQ(image.width, 1000);
  ASSERT_EQ(image.height, 700);
  ASSERT_EQ(image.rgb.size(), 1000u * 700u * 3u);
  const std::size_t corner = image.Offset(999, 699);
  for (int c = 0; c < 3; ++c)
    EXPECT_GT(static_cast<int>(image.rgb[corner + c]), 60) << "channel " << c;
  EXPECT_GT(LumaVariance(image), kMinNonBlankLumaVariance);
}

TEST_F(RenderTest, OddWidthRowsAreNotSheared) {
  // 333 * 3 bytes is not a multiple of 4: a wrong GL pack alignment would pad
  // rows and shear the picture. The blue post's left edge must stay vertical.
  OffscreenRenderer::Options options;
  options.width = 333;
  options.height = 217;
  OffscreenRenderer renderer(model_, options);
  const Image image = RenderFront(renderer);
  ASSERT_EQ(image.rgb.size(), 333u * 217u * 3u);
  const auto top = ProjectFront({1.15, -0.45, 0.75}, 333, 217);
  const auto bottom = ProjectFront({1.15, -0.45, 0.1}, 333, 217);
  std::vector<int> left_edges;
  for (int y = static_cast<int>(top[1]); y <= static_cast<int>(bottom[1]); ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::size_t o = image.Offset(x, y);
      if (image.rgb[o + 2] > 120 && image.rgb[o] < 80 && image.rgb[o + 1] < 100) {
        left_edges.push_back(x);
        break;
      }
    }
  }
  ASSERT_GT(left_edges.size(), 20u);
  const auto [lo, hi] = std::minmax_element(left_edges.begin(), left_edges.end());
  EXPECT_LE(*hi - *lo, 1) << "the post's left edge moves across rows";
}

TEST_F(RenderTest, RenderingTwiceGivesIdenticalPixels) {
  OffscreenRenderer renderer(model_, {});
  Overlay overlay;
  overlay.show_rangefinder_rays = true;
  overlay.markers.push_back({.pos = {0, 0, 1.2}, .radius = 0.05});
  const Image first = RenderFront(renderer, overlay);
  const Image second = RenderFront(renderer, overlay);
  EXPECT_TRUE(first == second);
}

TEST_F(RenderTest, SeparateRenderersGiveIdenticalPixels) {
  OffscreenRenderer a(model_, {});
  OffscreenRenderer b(model_, {});
  // Interleaved, so each render has to re-bind its own GL context.
  const Image a1 = RenderFront(a);
  const Image b1 = RenderFront(b);
  const Image a2 = RenderFront(a);
  EXPECT_TRUE(a1 == b1);
  EXPECT_TRUE(a1 == a2);
}

TEST_F(RenderTest, MultisamplesOptionIsApplied) {
  OffscreenRenderer default_samples(model_, {});
  OffscreenRenderer::Options aliased;
  aliased.multisamples = 0;
  OffscreenRenderer no_samples(model_, aliased);
  const Image smooth = RenderFront(default_samples);
  const Image jagged = RenderFront(no_samples);
  ASSERT_EQ(jagged.rgb.size(), smooth.rgb.size());
  // Only object edges differ; the bulk of the frame is the same.
  const DiffBox box = Diff(smooth, jagged);
  EXPECT_GT(box.count, 0);
  EXPECT_LT(box.count, smooth.width * smooth.height / 10);
  EXPECT_TRUE(jagged == RenderFront(no_samples));
}

TEST_F(RenderTest, ShadowAndReflectionOptionsAreApplied) {
  // The bundled scene has a shadow-casting light and a reflective floor.
  MjModelPtr scene = LoadModel(std::string(TESTBED_MODELS_DIR) + "/scene.xml");
  MjDataPtr data(mj_makeData(scene.get()));
  mj_forward(scene.get(), data.get());
  const CameraSpec camera = FreeCamera{.lookat = {0, 0, 0.5}, .distance = 2.5};
  auto render = [&](bool shadows, bool reflections) {
    OffscreenRenderer::Options o;
    o.shadows = shadows;
    o.reflections = reflections;
    OffscreenRenderer renderer(scene.get(), o);
    Image image;
    renderer.Render(data.get(), camera, {}, &image);
    return image;
  };
  const Image full = render(true, true);
  const Image no_shadows = render(false, true);
  const Image no_reflection = render(true, false);
  const Image neither = render(false, false);
  EXPECT_GT(Diff(full, no_shadows).count, 0);
  EXPECT_GT(Diff(full, no_reflection).count, 0);
  EXPECT_GT(Diff(no_shadows, neither).count, 0);
  EXPECT_GT(LumaVariance(neither), kMinNonBlankLumaVariance);
  EXPECT_TRUE(neither == render(false, false));
}

TEST_F(RenderTest, RowsAreTopDown) {
  OffscreenRenderer renderer(model_, {});
  const Image image = RenderFront(renderer);
  // Magenta ball at z = 1.6 is above the camera (z = 0.5): upper rows.
  int magenta = 0;
  const double magenta_row = MeanRowOf(
      image, [](int r, int g, int b) { return r > 120 && b > 120 && g < 60; }, &magenta);
  // Cyan box on the floor is below the camera: lower rows.
  int cyan = 0;
  const double cyan_row = MeanRowOf(
      image, [](int r, int g, int b) { return g > 150 && b > 150 && r < 80; }, &cyan);
  ASSERT_GT(magenta, 200);
  ASSERT_GT(cyan, 200);
  const double expected_magenta_row = ProjectFront({0, 0.5, 1.6}, 640, 480)[1];
  const double expected_cyan_row = ProjectFront({0, -1.2, 0.08}, 640, 480)[1];
  EXPECT_LT(magenta_row, 0.25 * image.height);
  EXPECT_NEAR(magenta_row, expected_magenta_row, 15.0);
  EXPECT_GT(cyan_row, 0.6 * image.height);
  EXPECT_NEAR(cyan_row, expected_cyan_row, 25.0);  // box, not a point: a loose check
}

TEST_F(RenderTest, OverlayPolylineChangesPixelsAlongItsProjection) {
  OffscreenRenderer renderer(model_, {});
  const Image plain = RenderFront(renderer);
  Overlay overlay;
  const std::array<double, 3> from{-0.5, 0.0, 0.5};
  const std::array<double, 3> to{0.5, 0.0, 0.5};
  overlay.polylines.push_back({.points = {from, to}, .rgba = {0, 1, 0, 1}, .width = 3.0});
  const Image with_line = RenderFront(renderer, overlay);

  const auto p0 = ProjectFront(from, 640, 480);
  const auto p1 = ProjectFront(to, 640, 480);
  const DiffBox box = Diff(plain, with_line);
  // At least a one-pixel-high run along the whole segment changed...
  ASSERT_GE(box.count, static_cast<int>(p1[0] - p0[0]));
  // ...and nothing outside a thin band around it.
  EXPECT_GE(box.min_x, p0[0] - kOverlayBandPx);
  EXPECT_LE(box.max_x, p1[0] + kOverlayBandPx);
  EXPECT_GE(box.min_y, p0[1] - kOverlayBandPx);
  EXPECT_LE(box.max_y, p0[1] + kOverlayBandPx);
  // The line's middle has the line's colour (unlit, so pure green).
  const std::size_t mid = with_line.Offset(320, static_cast<int>(p0[1]));
  EXPECT_LT(with_line.rgb[mid], 60);
  EXPECT_GT(with_line.rgb[mid + 1], 200);
  EXPECT_LT(with_line.rgb[mid + 2], 60);
}

TEST_F(RenderTest, OverlayMetricPolylineAndMarkerAppearWhereProjected) {
  OffscreenRenderer renderer(model_, {});
  const Image plain = RenderFront(renderer);

  Overlay tube;
  tube.polylines.push_back({.points = {{-0.5, 0, 0.9}, {0, 0, 0.9}, {0.5, 0, 0.9}},
                            .rgba = {1, 1, 0, 1},
                            .width = 0.03,
                            .width_unit = LineWidthUnit::kMeters});
  const DiffBox tube_box = Diff(plain, RenderFront(renderer, tube));
  const double tube_row = ProjectFront({0, 0, 0.9}, 640, 480)[1];
  const double half_px = 0.5 * 0.03 * (240 / std::tan(22.5 * std::numbers::pi / 180)) / 3.0;
  ASSERT_GT(tube_box.count, 0);
  EXPECT_GE(tube_box.min_y, tube_row - half_px - kOverlayBandPx);
  EXPECT_LE(tube_box.max_y, tube_row + half_px + kOverlayBandPx);

  Overlay marker;
  marker.markers.push_back({.pos = {0, 0, 1.2}, .radius = 0.05, .rgba = {1, 0.5, 0, 1}});
  const DiffBox marker_box = Diff(plain, RenderFront(renderer, marker));
  const auto centre = ProjectFront({0, 0, 1.2}, 640, 480);
  const double radius_px = 0.05 * (240 / std::tan(22.5 * std::numbers::pi / 180)) / 3.0;
  ASSERT_GT(marker_box.count, 0);
  EXPECT_NEAR(0.5 * (marker_box.min_x + marker_box.max_x), centre[0], 2.0);
  EXPECT_NEAR(0.5 * (marker_box.min_y + marker_box.max_y), centre[1], 2.0);
  EXPECT_LE(marker_box.max_x - marker_box.min_x, 2 * radius_px + kOverlayBandPx);
}

TEST_F(RenderTest, RangefinderRaysFollowTheFlag) {
  ASSERT_GT(data_->sensordata[0], 0.0) << "the test rangefinder should hit the post";
  OffscreenRenderer renderer(model_, {});
  Overlay rays;
  rays.show_rangefinder_rays = true;
  const Image off = RenderFront(renderer);
  const Image on = RenderFront(renderer, rays);
  const DiffBox box = Diff(off, on);
  ASSERT_GT(box.count, 100);
  const double ray_row = ProjectFront({0, -0.5, 0.2}, 640, 480)[1];
  EXPECT_GE(box.min_y, ray_row - kOverlayBandPx);
  EXPECT_LE(box.max_y, ray_row + kOverlayBandPx);
}

TEST_F(RenderTest, TextOverlayChangesOnlyItsCorner) {
  OffscreenRenderer renderer(model_, {});
  const Image plain = RenderFront(renderer);
  Overlay top_left;
  top_left.text.top_left = "scenario\nstep  t = 1.234 s";
  const Image with_text = RenderFront(renderer, top_left);
  const DiffBox box = Diff(plain, with_text);
  // Glyphs of two lines: hundreds of pixels, not a stray one...
  ASSERT_GT(box.count, 200);
  // ...all in the top-left corner (MuJoCo keeps a margin of a few pixels);
  // the rest of the frame is untouched.
  EXPECT_LT(box.min_x, 20);
  EXPECT_LT(box.min_y, 20);
  EXPECT_LT(box.max_x, 640 / 2);
  EXPECT_LT(box.max_y, 480 / 4);

  Overlay bottom_right;
  bottom_right.text.bottom_right = "error 1.5 mm";
  const DiffBox other = Diff(plain, RenderFront(renderer, bottom_right));
  ASSERT_GT(other.count, 100);
  EXPECT_GT(other.min_x, 640 / 2);
  EXPECT_GT(other.min_y, 480 * 3 / 4);
  EXPECT_GT(other.max_x, 640 - 20);
  EXPECT_GT(other.max_y, 480 - 20);
}

TEST_F(RenderTest, FontScaleSetsTheTextSize) {
  Overlay overlay;
  overlay.text.top_left = "pose 12/50";
  OffscreenRenderer::Options small;
  small.font_scale = mjFONTSCALE_100;
  OffscreenRenderer::Options large;
  large.font_scale = mjFONTSCALE_200;
  OffscreenRenderer small_renderer(model_, small);
  OffscreenRenderer large_renderer(model_, large);
  const DiffBox a = Diff(RenderFront(small_renderer), RenderFront(small_renderer, overlay));
  const DiffBox b = Diff(RenderFront(large_renderer), RenderFront(large_renderer, overlay));
  ASSERT_GT(a.count, 0);
  // Twice the font: about twice as wide and as tall a block.
  EXPECT_GT(b.max_x, 1.6 * a.max_x);
  EXPECT_GT(b.max_y, 1.6 * a.max_y);

  OffscreenRenderer::Options odd;
  odd.font_scale = 120;
  std::string why;
  EXPECT_FALSE(odd.IsValid(&why));
  EXPECT_TRUE(Contains(why, "font_scale"));
}

TEST_F(RenderTest, UnknownCameraNameThrowsWithNameAndChoices) {
  OffscreenRenderer renderer(model_, {});
  Image image;
  try {
    renderer.Render(data_, NamedCamera{"no_such_camera"}, {}, &image);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "no_such_camera"));
    EXPECT_TRUE(Contains(e.what(), "\"front\""));
    EXPECT_TRUE(Contains(e.what(), "\"top\""));
  }
}

TEST_F(RenderTest, InvalidOptionsAreRejected) {
  OffscreenRenderer::Options options;
  std::string why;
  EXPECT_TRUE(options.IsValid(&why));
  options.width = 0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_TRUE(Contains(why, "width"));
  EXPECT_THROW(OffscreenRenderer(model_, options), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(nullptr, OffscreenRenderer::Options{}), std::invalid_argument);
}

TEST_F(RenderTest, OverlayBeyondSceneCapacityThrows) {
  OffscreenRenderer::Options options;
  options.max_scene_geoms = 30;  // the model itself needs ~10
  OffscreenRenderer renderer(model_, options);
  Overlay overlay;
  overlay.markers.resize(40);
  Image image;
  EXPECT_THROW(renderer.Render(data_, NamedCamera{"front"}, overlay, &image), std::length_error);
  overlay.markers.resize(5);
  EXPECT_NO_THROW(renderer.Render(data_, NamedCamera{"front"}, overlay, &image));

  // A scene too small for the model's own geoms: MuJoCo would drop some and
  // only warn, so the renderer refuses instead.
  OffscreenRenderer::Options tiny;
  tiny.max_scene_geoms = 3;
  OffscreenRenderer cramped(model_, tiny);
  EXPECT_THROW(cramped.Render(data_, NamedCamera{"front"}, {}, &image), std::length_error);
  // That warning is this test's subject, not a fault: expected once, then
  // cleared for the fixture.
  EXPECT_EQ(MujocoWarningCount(), 1);
  ResetMujocoWarnings();
}

TEST_F(RenderTest, PngRoundTripIsExactAndReproducible) {
  ScratchDir dir;
  OffscreenRenderer renderer(model_, {});
  const Image image = RenderFront(renderer);
  const fs::path a = dir.path() / "a.png";
  const fs::path b = dir.path() / "b.png";
  WritePng(a.string(), image);
  WritePng(b.string(), image);
  EXPECT_TRUE(ReadPng(a.string()) == image);
  EXPECT_EQ(FileBytes(a), FileBytes(b)) << "same pixels must give the same bytes";
  EXPECT_EQ(FileNames(dir.path()), (std::vector<std::string>{"a.png", "b.png"}))
      << "no .tmp file may be left behind";

  const Image odd = Gradient(37, 11, 5);
  WritePng(a.string(), odd);  // overwrites
  EXPECT_TRUE(ReadPng(a.string()) == odd);
  for (int level : {0, 9}) {
    WritePng(b.string(), image, level);
    EXPECT_TRUE(ReadPng(b.string()) == image) << "level " << level;
  }
  EXPECT_THROW(WritePng(b.string(), image, 10), std::invalid_argument);
}

TEST_F(RenderTest, PngErrorsNameThePath) {
  ScratchDir dir;
  const std::string missing = (dir.path() / "no_such_dir" / "x.png").string();
  try {
    WritePng(missing, Gradient(4, 4, 0));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), missing));
    EXPECT_TRUE(Contains(e.what(), "No such file or directory"));
  }
  EXPECT_THROW(WritePng((dir.path() / "bad.png").string(), Image{2, 2, {1, 2, 3}}),
               std::invalid_argument);
  try {
    ReadPng(missing);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), missing));
  }
}

TEST_F(RenderTest, FrameSequenceWriterWritesNumberedFrames) {
  ScratchDir dir;
  const fs::path out = dir.path() / "frames";  // created by the writer
  std::vector<Image> expected;
  OffscreenRenderer renderer(model_, {});
  FrameSequenceWriter::Options options;
  options.first_index = 3;
  options.worker_threads = 2;
  options.queue_capacity = 2;  // smaller than the frame count: exercises back-pressure
  {
    FrameSequenceWriter writer(out.string(), options);
    for (int i = 0; i < 6; ++i) {
      Image image;
      if (i % 2 == 0) {
        renderer.Render(data_, FreeCamera{.azimuth_deg = 30.0 * i}, {}, &image);
      } else {
        image = Gradient(64, 48, i);
      }
      expected.push_back(image);
      writer.Push(std::move(image));
    }
    writer.Finish();
    EXPECT_EQ(writer.frames_written(), 6);
    EXPECT_THROW(writer.Push(Gradient(4, 4, 0)), std::logic_error);
  }
  ASSERT_EQ(FileNames(out),
            (std::vector<std::string>{"frame_00003.png", "frame_00004.png", "frame_00005.png",
                                      "frame_00006.png", "frame_00007.png", "frame_00008.png"}));
  for (int i = 0; i < 6; ++i) {
    const fs::path file = out / FrameSequenceWriter::FrameFileName(3 + i);
    EXPECT_TRUE(ReadPng(file.string()) == expected[static_cast<std::size_t>(i)]) << file;
  }
}

TEST_F(RenderTest, FrameSequenceWriterReportsUnwritableDirectory) {
  ScratchDir dir;
  // A regular file where the directory should be: the constructor reports it.
  const fs::path blocker = dir.path() / "not_a_dir";
  std::ofstream(blocker) << "x";
  try {
    FrameSequenceWriter writer(blocker.string());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), blocker.string()));
  }

  // The directory disappears after construction (tests run as root, so
  // permissions cannot be used): workers fail, and Push or Finish reports it.
  const fs::path vanishing = dir.path() / "vanishing";
  FrameSequenceWriter writer(vanishing.string());
  fs::remove_all(vanishing);
  bool reported = false;
  try {
    for (int i = 0; i < 20; ++i) writer.Push(Gradient(16, 16, i));
    writer.Finish();
  } catch (const std::runtime_error& e) {
    reported = true;
    EXPECT_TRUE(Contains(e.what(), vanishing.string()));
  }
  EXPECT_TRUE(reported);
  EXPECT_EQ(writer.frames_written(), 0);
  EXPECT_THROW(writer.Finish(), std::runtime_error) << "the error stays reported";
}

TEST_F(RenderTest, FrameSequenceWriterDestructorFinishes) {
  ScratchDir dir;
  {
    FrameSequenceWriter writer(dir.path().string());
    for (int i = 0; i < 3; ++i) writer.Push(Gradient(8, 8, i));
  }  // no Finish(): the destructor drains the queue
  EXPECT_EQ(FileNames(dir.path()).size(), 3u);
}

}  // namespace
}  // namespace testbed::sim
