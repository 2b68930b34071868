// Auto-framing, checked against MuJoCo's own camera: the free camera it
// returns is handed to mjv_updateScene, and every framed ball is projected
// with the position, axes and frustum MuJoCo computes from it. Every ball
// must lie inside the frame less the margin, and one must touch that line
// (the distance is the smallest that fits, not merely one that fits).

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include "mujoco_adapter/mujoco_handles.h"
#include "sim/render/auto_framing.h"
#include "tests/mujoco_test_fixture.h"

namespace testbed::sim {
namespace {

const std::string kScenePath = std::string(TESTBED_TEST_DATA_DIR) + "/render_scene.xml";

struct Projection {
  double worst = 0.0;  ///< largest (|lateral| + radius) / ((depth - radius) · tan) over balls
};

// How far out each ball reaches, as a share of the half-frame, seen by
// MuJoCo's camera for `camera` (1 = on the frame's edge).
Projection Project(const mjModel* m, mjData* d, const FreeCamera& camera, double aspect,
                   const std::vector<FramedBall>& balls) {
  mjvScene scene;
  mjv_defaultScene(&scene);
  mjv_makeScene(m, &scene, 2000);
  mjvOption option;
  mjv_defaultOption(&option);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  std::copy(camera.lookat.begin(), camera.lookat.end(), cam.lookat);
  cam.distance = camera.distance;
  cam.azimuth = camera.azimuth_deg;
  cam.elevation = camera.elevation_deg;
  mjv_updateScene(m, d, &option, nullptr, &cam, mjCAT_ALL, &scene);
  // Mono rendering uses the average of the two eyes' cameras.
  const mjvGLCamera gl = mjv_averageCamera(scene.camera, scene.camera + 1);
  const double tan_v = gl.frustum_top / gl.frustum_near;
  const double tan_h = tan_v * aspect;
  const float* f = gl.forward;
  const float* u = gl.up;
  const double r[3] = {f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2],
                       f[0] * u[1] - f[1] * u[0]};
  Projection out;
  for (const FramedBall& b : balls) {
    double v[3];
    for (int i = 0; i < 3; ++i) v[i] = b.centre[i] - gl.pos[i];
    const double depth = v[0] * f[0] + v[1] * f[1] + v[2] * f[2];
    const double up = v[0] * u[0] + v[1] * u[1] + v[2] * u[2];
    const double right = v[0] * r[0] + v[1] * r[1] + v[2] * r[2];
    EXPECT_GT(depth - b.radius, 0.0) << "a ball behind the camera";
    out.worst = std::max({out.worst, (std::abs(right) + b.radius) / ((depth - b.radius) * tan_h),
                          (std::abs(up) + b.radius) / ((depth - b.radius) * tan_v)});
  }
  mjv_freeScene(&scene);
  return out;
}

class AutoFramingTest : public testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    model_ = LoadModel(kScenePath);
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
  }
  MjModelPtr model_;
  MjDataPtr data_;
};

TEST_F(AutoFramingTest, EveryVisibleGeomButTheFloorIsFramed) {
  // render_scene.xml: two boxes, two balls and a post; the floor is a plane.
  const std::vector<FramedBall> balls = VisibleBalls(model_.get(), data_.get(), {}, {});
  ASSERT_EQ(balls.size(), 5u);
  const int ball = mj_name2id(model_.get(), mjOBJ_GEOM, "green_ball");
  const auto found = std::find_if(balls.begin(), balls.end(), [&](const FramedBall& b) {
    return b.centre == std::array<double, 3>{0.7, 0.3, 0.25};
  });
  ASSERT_NE(found, balls.end());
  EXPECT_DOUBLE_EQ(found->radius, model_->geom_rbound[ball]);
}

TEST_F(AutoFramingTest, TheBallsFillTheFrameLessTheMarginFromEveryAngle) {
  Overlay overlay;
  overlay.markers.push_back({.pos = {2.0, 1.5, 1.0}, .radius = 0.06});
  overlay.polylines.push_back({.points = {{2.0, 1.5, 1.0}, {-1.0, -0.5, 0.3}}});
  const std::vector<FramedBall> balls = VisibleBalls(model_.get(), data_.get(), {}, overlay);
  ASSERT_EQ(balls.size(), 8u);
  for (const double azimuth : {0.0, 90.0, 145.0, -120.0}) {
    for (const double elevation : {-60.0, -20.0, 0.0, 15.0}) {
      for (const double aspect : {4.0 / 3.0, 16.0 / 9.0, 0.75}) {
        FramingRequest request;
        request.azimuth_deg = azimuth;
        request.elevation_deg = elevation;
        request.aspect = aspect;
        const FreeCamera camera = FramingCamera(model_.get(), balls, request);
        EXPECT_EQ(camera.azimuth_deg, azimuth);
        EXPECT_EQ(camera.elevation_deg, elevation);
        const double worst = Project(model_.get(), data_.get(), camera, aspect, balls).worst;
        // Inside the frame less 5 % on each side, and touching that line
        // (MuJoCo's frustum is computed in float: 1e-5).
        EXPECT_LE(worst, 0.9 + 1e-5) << azimuth << " " << elevation << " " << aspect;
        EXPECT_GE(worst, 0.9 - 1e-5) << azimuth << " " << elevation << " " << aspect;
      }
    }
  }
}

TEST_F(AutoFramingTest, AGivenLookAtOrDistanceIsKept) {
  const std::vector<FramedBall> balls = VisibleBalls(model_.get(), data_.get(), {}, {});
  FramingRequest request;
  request.lookat = std::array<double, 3>{0.0, 0.0, 0.2};
  const FreeCamera fitted = FramingCamera(model_.get(), balls, request);
  EXPECT_EQ(fitted.lookat, *request.lookat);
  EXPECT_NEAR(Project(model_.get(), data_.get(), fitted, request.aspect, balls).worst, 0.9, 1e-5);
  request.distance = 7.5;
  EXPECT_EQ(FramingCamera(model_.get(), balls, request).distance, 7.5);
  EXPECT_EQ(FramingCamera(model_.get(), {}, {}).distance, 2.0);
}

// A robot counts as the ring each of its geoms sweeps about the base's
// vertical axis: frames taken while its first joint turns keep it in view.
TEST_F(AutoFramingTest, ASweptRobotIsItsRingsAboutTheBase) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("auto_framing_" + std::to_string(getpid()) + ".xml");
  std::ofstream(file) << R"(<mujoco><worldbody>
      <body name="base" pos="1 2 0"><joint type="hinge" axis="0 0 1"/>
        <geom type="sphere" size="0.1" pos="0.3 0.4 0.5"/></body>
    </worldbody></mujoco>)";
  MjModelPtr model = LoadModel(file.string());
  std::filesystem::remove(file);
  MjDataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  const int base = mj_name2id(model.get(), mjOBJ_BODY, "base");
  const std::vector<FramedBall> balls = VisibleBalls(model.get(), data.get(), {base}, {});
  ASSERT_EQ(balls.size(), 16u);
  for (const FramedBall& b : balls) {
    EXPECT_NEAR(std::hypot(b.centre[0] - 1.0, b.centre[1] - 2.0), 0.5, 1e-12);
    EXPECT_NEAR(b.centre[2], 0.5, 1e-12);
    EXPECT_DOUBLE_EQ(b.radius, 0.1);
  }
}

}  // namespace
}  // namespace testbed::sim
