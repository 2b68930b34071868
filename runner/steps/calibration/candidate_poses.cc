#include "runner/steps/calibration/candidate_poses.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "models/description/robot_catalog.h"
#include "sim/world.h"

namespace testbed::runner {

NominalCell::NominalCell(const std::string& mjcf_path, const std::vector<sim::WorldObject>& objects,
                         const models::RobotDescription& robot, int num_reflectors,
                         const Eigen::Isometry3d& X_WS_declared,
                         const sim::LaserTrackerOptions& tracker_spec)
    : robot_(robot), X_WS_declared_(X_WS_declared), tracker_spec_(tracker_spec) {
  // A World gives us the composed scene (objects included) on the nominal
  // geometry; we keep our own copy of its model and data.
  sim::World::Options options;
  options.mjcf_path = mjcf_path;
  options.objects = objects;
  // The robot itself, in case the catalog does not know it (a user's own).
  if (!models::IsBundledRobot(robot.name)) options.robots = {&robot};
  const sim::World world(options);
  model_.reset(mj_copyModel(nullptr, world.model()));
  data_.reset(mj_makeData(model_.get()));
  mjModel* m = model_.get();
  for (const std::string& name : robot.joint_names) {
    qpos_address_.push_back(m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, name.c_str())]);
  }
  if (num_reflectors < 1 || num_reflectors > static_cast<int>(robot.reflector_sites.size())) {
    throw std::invalid_argument("the " + robot.name + " carries " +
                                std::to_string(robot.reflector_sites.size()) + " reflectors, " +
                                std::to_string(num_reflectors) + " requested");
  }
  for (int k = 0; k < num_reflectors; ++k) {
    reflector_sites_.push_back(
        mj_name2id(m, mjOBJ_SITE, robot.reflector_sites[static_cast<size_t>(k)].c_str()));
  }
  // Chain link of each body, to tell adjacent links apart; robot–robot
  // contacts are switched on in our copy (the simulation leaves them off).
  link_of_body_.assign(static_cast<size_t>(m->nbody), -1);
  const int base = mj_name2id(m, mjOBJ_BODY, robot.base_body.c_str());
  link_of_body_[static_cast<size_t>(base)] = 0;
  for (size_t i = 0; i < robot.joint_names.size(); ++i) {
    const int joint = mj_name2id(m, mjOBJ_JOINT, robot.joint_names[i].c_str());
    link_of_body_[static_cast<size_t>(m->jnt_bodyid[joint])] = static_cast<int>(i) + 1;
  }
  for (int g = 0; g < m->ngeom; ++g) {
    if (link_of_body_[static_cast<size_t>(m->geom_bodyid[g])] >= 0) m->geom_conaffinity[g] |= 2;
  }
  SetQ(robot.q_home_rad);
  X_WB_ = Eigen::Isometry3d::Identity();
  X_WB_.translation() = Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * base);
  X_WB_.linear() =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * base);
  const int flange = mj_name2id(m, mjOBJ_SITE, robot.flange_site.c_str());
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();
  X_WF.translation() = Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * flange);
  X_WF.linear() =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->site_xmat + 9 * flange);
  for (int site : reflector_sites_) {
    reflectors_F_.push_back(X_WF.inverse() * Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(
                                                 data_->site_xpos + 3 * site)));
  }
}

Eigen::Vector3d NominalCell::SiteInFlange(const std::string& site_name) {
  const mjModel* m = model_.get();
  const int site = mj_name2id(m, mjOBJ_SITE, site_name.c_str());
  if (site < 0) throw std::runtime_error("the model has no site '" + site_name + "'");
  SetQ(robot_.q_home_rad);
  const auto pose = [&](int s) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * s);
    X.linear() =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->site_xmat + 9 * s);
    return X;
  };
  const int flange = mj_name2id(m, mjOBJ_SITE, robot_.flange_site.c_str());
  return pose(flange).inverse() * pose(site).translation();
}

void NominalCell::SetQ(const Eigen::VectorXd& q) {
  for (size_t i = 0; i < qpos_address_.size(); ++i) {
    data_->qpos[qpos_address_[i]] = q[static_cast<Eigen::Index>(i)];
  }
  mj_kinematics(model_.get(), data_.get());
}

bool NominalCell::Collides(const Eigen::VectorXd& q) {
  SetQ(q);
  mj_collision(model_.get(), data_.get());
  const mjModel* m = model_.get();
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& contact = data_->contact[c];
    if (contact.dist >= 0) continue;
    const int a = link_of_body_[static_cast<size_t>(m->geom_bodyid[contact.geom1])];
    const int b = link_of_body_[static_cast<size_t>(m->geom_bodyid[contact.geom2])];
    if (a >= 0 && b >= 0) {
      // Capsules of links one or two apart overlap by design at the joints.
      if (std::abs(a - b) >= 3) return true;
    } else if (a >= 0 || b >= 0) {
      // Robot against the world, except the base standing on the floor.
      if (a != 0 && b != 0) return true;
    }
  }
  return false;
}

std::vector<int> NominalCell::PredictVisible(const Eigen::VectorXd& q) {
  SetQ(q);
  std::vector<int> visible;
  double best_facing = -2.0;  // cos of the incidence angle of the best reflector so far
  const Eigen::Vector3d o = X_WS_declared_.translation();
  for (size_t k = 0; k < reflector_sites_.size(); ++k) {
    const int site = reflector_sites_[k];
    const Eigen::Vector3d p(Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * site));
    const Eigen::Vector3d beam = p - o;
    const double range = beam.norm();
    if (range > tracker_spec_.max_range_m) continue;
    const Eigen::Vector3d u = beam / range;
    mjtNum pnt[3] = {o.x(), o.y(), o.z()};
    mjtNum vec[3] = {u.x(), u.y(), u.z()};
    int geom = -1;
    const mjtNum hit = mj_ray(model_.get(), data_.get(), pnt, vec, nullptr, 1, -1, &geom);
    // A wider margin than the tracker's own: the real pose differs a little.
    if (hit >= 0 && hit < range - 5e-3) continue;
    const Eigen::Vector3d normal(data_->site_xmat[9 * site + 2], data_->site_xmat[9 * site + 5],
                                 data_->site_xmat[9 * site + 8]);
    const double facing = normal.dot(-u);
    if (tracker_spec_.reflector == sim::ReflectorType::kStaticReflector) {
      // 2° inside the cone, for the same reason.
      const double limit =
          tracker_spec_.acceptance_half_angle_rad - 2.0 * 3.14159265358979323846 / 180.0;
      if (facing < std::cos(limit)) continue;
    }
    if (reflector_reading_ == ReflectorReading::kBest) {
      if (facing <= best_facing) continue;
      visible.clear();
      best_facing = facing;
    }
    visible.push_back(static_cast<int>(k));
  }
  return visible;
}

std::vector<CandidatePose> NominalCell::Draw(int count, int max_draws, double joint_margin_rad,
                                             std::mt19937_64& rng, CandidateStats* stats) {
  const Eigen::VectorXd margin = Eigen::VectorXd::Constant(robot_.num_joints(), joint_margin_rad);
  return Draw(count, max_draws, robot_.q_min_rad + margin, robot_.q_max_rad - margin, rng, stats);
}

std::vector<CandidatePose> NominalCell::Draw(int count, int max_draws, const Eigen::VectorXd& lo,
                                             const Eigen::VectorXd& hi, std::mt19937_64& rng,
                                             CandidateStats* stats) {
  std::vector<CandidatePose> out;
  const int n = robot_.num_joints();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  while (static_cast<int>(out.size()) < count && stats->drawn < max_draws) {
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = lo[i] + (hi[i] - lo[i]) * unit(rng);
    ++stats->drawn;
    if (Collides(q)) {
      ++stats->colliding;
      continue;
    }
    std::vector<int> visible = PredictVisible(q);
    if (visible.empty()) {
      ++stats->invisible;
      continue;
    }
    out.push_back({q, std::move(visible)});
  }
  return out;
}

Eigen::MatrixXd CandidateJacobian(const calib::GeometricModel& model, const CandidatePose& c,
                                  const sim::LaserTrackerOptions& spec, bool whiten,
                                  const Eigen::VectorXd* tau) {
  Eigen::VectorXd p;
  Eigen::MatrixXd J;
  model.PointsAndJacobian(c.q, Eigen::VectorXd::Zero(model.num_parameters()), &p, &J, tau);
  Eigen::MatrixXd out(3 * static_cast<Eigen::Index>(c.visible_reflectors.size()), J.cols());
  for (size_t r = 0; r < c.visible_reflectors.size(); ++r) {
    const int k = c.visible_reflectors[r];
    Eigen::Matrix3d W = Eigen::Matrix3d::Identity();
    if (whiten) {
      W = sim::CartesianCovariance(spec, p.segment<3>(3 * k)).inverse().llt().matrixL().transpose();
    }
    out.middleRows(3 * static_cast<Eigen::Index>(r), 3) = W * J.middleRows(3 * k, 3);
  }
  return out;
}

}  // namespace testbed::runner
