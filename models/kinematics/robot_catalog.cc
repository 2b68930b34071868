#include "models/kinematics/robot_catalog.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "models/kinematics/elementary_transforms.h"

namespace testbed::models {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

Eigen::VectorXd Vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

std::vector<std::string> Names(const std::string& prefix,
                               std::initializer_list<const char*> suffixes) {
  std::vector<std::string> out;
  for (const char* s : suffixes) out.push_back(prefix + s);
  return out;
}

JointGeometry Mdh(double a, double alpha, double d) {
  return {JointConvention::kModifiedDenavitHartenberg, a, alpha, d, 0.0, 0.0};
}
JointGeometry Dh(double d, double theta, double a, double alpha) {
  return {JointConvention::kDenavitHartenberg, a, alpha, d, theta, 0.0};
}
JointGeometry Hayati(double theta, double a, double alpha, double beta) {
  return {JointConvention::kHayati, a, alpha, 0.0, theta, beta};
}

RobotDescription MakePanda() {
  // Franka's published MDH table; the seed's nominal lengths are its d1, d3,
  // a4, a5, d5 and a7.
  KinematicChain chain(
      {Mdh(0, 0, 0.333), Mdh(0, -kPi / 2, 0), Mdh(0, kPi / 2, 0.316), Mdh(0.0825, kPi / 2, 0),
       Mdh(-0.0825, -kPi / 2, 0.384), Mdh(0, kPi / 2, 0), Mdh(0.088, kPi / 2, 0)},
      Eigen::Isometry3d::Identity(), TransZ(0.107));
  RobotDescription r{"panda",
                     std::move(chain),
                     "panda_link0",
                     "panda_flange",
                     Names("panda_joint", {"1", "2", "3", "4", "5", "6", "7"}),
                     Names("panda_motor", {"1", "2", "3", "4", "5", "6", "7"}),
                     Vec({-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973}),
                     Vec({2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973}),
                     Vec({2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100}),
                     Vec({87, 87, 87, 87, 12, 12, 12}),
                     Vec({0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4}),
                     {"panda_reflector1", "panda_reflector2", "panda_reflector3"}};
  return r;
}

RobotDescription MakeKr5() {
  // Seed 002 Table 1 (mm, deg → m, rad); joint 2 in Hayati form with β2 = 0.
  // Limits are KUKA's ranges (A1 ±170°, A2 −190…45°, A3 −119…165°, A4 ±190°,
  // A5 ±120°, A6 ±358°) expressed in the table's convention, in which θ2 and
  // θ3 turn the opposite way to KUKA's A2 and A3 (θ2 = −A2, θ3 = −A3): so
  // θ2 = +90° raises the upper arm and the home pose is KUKA's
  // A2 = −90°, A3 = +90° with the flange pointing down.
  KinematicChain chain({Dh(0.335, 0, 0.075, 90 * kDeg), Hayati(0, 0.270, 0, 0),
                        Dh(0, 90 * kDeg, 0.090, 90 * kDeg), Dh(0.295, 0, 0, 90 * kDeg),
                        Dh(0, 180 * kDeg, 0, 90 * kDeg), Dh(0.080, 0, 0, 0)});
  RobotDescription r{
      "kr5",
      std::move(chain),
      "kr5_base",
      "kr5_flange",
      Names("kr5_joint", {"1", "2", "3", "4", "5", "6"}),
      Names("kr5_motor", {"1", "2", "3", "4", "5", "6"}),
      Vec({-170 * kDeg, -45 * kDeg, -165 * kDeg, -190 * kDeg, -120 * kDeg, -358 * kDeg}),
      Vec({170 * kDeg, 190 * kDeg, 119 * kDeg, 190 * kDeg, 120 * kDeg, 358 * kDeg}),
      Vec({375 * kDeg, 300 * kDeg, 375 * kDeg, 410 * kDeg, 410 * kDeg, 660 * kDeg}),
      Vec({150, 150, 80, 30, 30, 20}),
      Vec({0, kPi / 2, -kPi / 2, 0, kPi / 2, 0}),
      {"kr5_target"}};
  return r;
}

RobotDescription MakeYumiArm(const std::string& name, const std::string& side) {
  // Seed 004 Table 3.1, physical order; Table 3.2's limits follow ABB's
  // labels, so ABB joint 7 is the third hinge of the chain.
  KinematicChain chain({Dh(0.110, 0, -0.030, -kPi / 2), Dh(0, 0, 0.030, kPi / 2),
                        Dh(0.2465, 0, 0.0405, -kPi / 2), Dh(0, 0, -0.0405, kPi / 2),
                        Dh(0.265, 0, 0.0135, -kPi / 2), Dh(0, 0, -0.027, kPi / 2),
                        Dh(0.032, 0, 0, 0)});
  const std::string p = "yumi_" + side + "_";
  RobotDescription r{
      name,
      std::move(chain),
      p + "base",
      "flange_" + side,
      Names(p + "joint", {"1", "2", "7", "3", "4", "5", "6"}),
      Names(p + "motor", {"1", "2", "7", "3", "4", "5", "6"}),
      Vec({-168.5 * kDeg, -143.5 * kDeg, -168.5 * kDeg, -123.5 * kDeg, -290 * kDeg, -88 * kDeg,
           -229 * kDeg}),
      Vec({168.5 * kDeg, 43.5 * kDeg, 168.5 * kDeg, 80 * kDeg, 290 * kDeg, 138 * kDeg, 229 * kDeg}),
      Vec({180 * kDeg, 180 * kDeg, 180 * kDeg, 180 * kDeg, 400 * kDeg, 400 * kDeg, 400 * kDeg}),
      Vec({36, 36, 24, 24, 12, 12, 6}),
      Vec({0, -kPi / 4, 0, -kPi / 4, 0, kPi / 4, 0}),
      {}};
  return r;
}

}  // namespace

const RobotDescription& Panda() {
  static const RobotDescription r = MakePanda();
  return r;
}
const RobotDescription& Kr5() {
  static const RobotDescription r = MakeKr5();
  return r;
}
const RobotDescription& YumiRight() {
  static const RobotDescription r = MakeYumiArm("yumi_right", "r");
  return r;
}
const RobotDescription& YumiLeft() {
  static const RobotDescription r = MakeYumiArm("yumi_left", "l");
  return r;
}

const std::vector<const RobotDescription*>& AllRobots() {
  static const std::vector<const RobotDescription*> all = {&Panda(), &Kr5(), &YumiRight(),
                                                           &YumiLeft()};
  return all;
}

const RobotDescription& RobotByName(std::string_view name) {
  std::string choices;
  for (const RobotDescription* r : AllRobots()) {
    if (r->name == name) return *r;
    choices += (choices.empty() ? "" : ", ") + r->name;
  }
  throw std::invalid_argument("unknown robot '" + std::string(name) +
                              "' (expected one of: " + choices + ")");
}

}  // namespace testbed::models
