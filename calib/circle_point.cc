#include "calib/circle_point.h"

#include "calib/ceres_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <Eigen/SVD>
#include <ceres/ceres.h>

#include "models/kinematics/elementary_transforms.h"

namespace testbed::calib {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::string Fmt(const char* format, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), format, a, b, c, d);
  return buf;
}

// r_k = |(x_k, y_k) − (cx, cy)| − r (the geometric circle distance).
class CircleResidual : public ceres::SizedCostFunction<1, 3> {
 public:
  CircleResidual(double x, double y) : x_(x), y_(y) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* p = parameters[0];
    const double dx = x_ - p[0], dy = y_ - p[1];
    const double rho = std::hypot(dx, dy);
    residuals[0] = rho - p[2];
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      const double inv = rho > 0.0 ? 1.0 / rho : 0.0;
      jacobians[0][0] = -dx * inv;
      jacobians[0][1] = -dy * inv;
      jacobians[0][2] = -1.0;
    }
    return true;
  }

 private:
  double x_, y_;
};

double WrapNear(double angle, double reference) {
  double a = angle;
  while (a - reference > kPi) a -= 2.0 * kPi;
  while (a - reference <= -kPi) a += 2.0 * kPi;
  return a;
}

struct Frame {
  Eigen::Vector3d origin, x, z;
};

}  // namespace

PlaneFit FitPlane(const std::vector<Eigen::Vector3d>& points, double collinear_tol_m) {
  const int n = static_cast<int>(points.size());
  if (n < 3)
    throw std::invalid_argument("plane fit: " + std::to_string(n) + " points, at least 3 needed");
  PlaneFit fit;
  for (const Eigen::Vector3d& p : points) fit.centroid += p;
  fit.centroid /= n;
  Eigen::MatrixXd A(n, 3);
  for (int k = 0; k < n; ++k)
    A.row(k) = (points[static_cast<size_t>(k)] - fit.centroid).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinV);
  const Eigen::Vector3d s = svd.singularValues();
  const double scale = std::sqrt(static_cast<double>(n));
  if (s[0] <= collinear_tol_m * scale) {
    throw std::invalid_argument("plane fit: the " + std::to_string(n) +
                                " points coincide (spread " + Fmt("%.3g m)", s[0] / scale));
  }
  if (s[1] <= collinear_tol_m * scale) {
    throw std::invalid_argument(
        "plane fit: the " + std::to_string(n) + " points are collinear (RMS off their line " +
        Fmt("%.3g m", s[1] / scale) + "), so they define no plane or circle");
  }
  fit.normal = svd.matrixV().col(2).normalized();
  fit.rms_m = s[2] / scale;
  return fit;
}

bool CircleFitOptions::IsValid(std::string* why) const {
  if (min_points < 3) {
    *why = "min_points must be at least 3";
    return false;
  }
  if (!(min_arc_deg >= 0.0 && min_arc_deg < 360.0)) {
    *why = "min_arc_deg must be in [0, 360)";
    return false;
  }
  if (!(point_sigma_m >= 0.0) || !(max_center_sigma_m > 0.0) || max_iterations < 1) {
    *why = "point_sigma_m ≥ 0, max_center_sigma_m > 0 and max_iterations ≥ 1 required";
    return false;
  }
  return true;
}

CircleFit FitCircle(const std::vector<Eigen::Vector3d>& points,
                    const std::vector<double>& joint_angles_rad, const CircleFitOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("circle fit options: " + why);
  const int n = static_cast<int>(points.size());
  if (joint_angles_rad.size() != points.size()) {
    throw std::invalid_argument("circle fit: " + std::to_string(n) + " points but " +
                                std::to_string(joint_angles_rad.size()) + " joint angles");
  }
  if (n < options.min_points) {
    throw std::invalid_argument("circle fit: " + std::to_string(n) + " points, at least " +
                                std::to_string(options.min_points) +
                                " needed (3 points fit any circle exactly)");
  }
  CircleFit fit;
  fit.num_points = n;
  const PlaneFit plane = FitPlane(points);
  fit.plane_rms_m = plane.rms_m;
  // In-plane basis and coordinates (projection onto the plane).
  Eigen::Vector3d u = points.front() - plane.centroid;
  u -= u.dot(plane.normal) * plane.normal;
  u.normalize();
  const Eigen::Vector3d v = plane.normal.cross(u);
  std::vector<double> x(static_cast<size_t>(n)), y(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d d = points[static_cast<size_t>(k)] - plane.centroid;
    x[static_cast<size_t>(k)] = d.dot(u);
    y[static_cast<size_t>(k)] = d.dot(v);
  }
  // Algebraic (Kåsa) start: x² + y² + D x + E y + F = 0 in least squares.
  Eigen::MatrixXd M(n, 3);
  Eigen::VectorXd b(n);
  for (int k = 0; k < n; ++k) {
    const double xk = x[static_cast<size_t>(k)], yk = y[static_cast<size_t>(k)];
    M.row(k) << xk, yk, 1.0;
    b[k] = -(xk * xk + yk * yk);
  }
  const Eigen::Vector3d def = M.colPivHouseholderQr().solve(b);
  double p[3] = {-def[0] / 2.0, -def[1] / 2.0, 0.0};
  const double r2 = p[0] * p[0] + p[1] * p[1] - def[2];
  if (!(r2 > 0.0) || !std::isfinite(r2)) {
    throw std::invalid_argument("circle fit: the " + std::to_string(n) +
                                " projected points admit no circle");
  }
  p[2] = std::sqrt(r2);
  // Geometric refinement.
  ceres::Problem problem;
  for (int k = 0; k < n; ++k) {
    problem.AddResidualBlock(
        new CircleResidual(x[static_cast<size_t>(k)], y[static_cast<size_t>(k)]), nullptr, p);
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-16;
  solver.parameter_tolerance = 1e-16;
  solver.gradient_tolerance = 1e-20;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  fit.solver = FromCeres(summary);
  // Residuals, Jacobian and the centre's covariance.
  Eigen::MatrixXd J(n, 3);
  double rss = 0.0;
  std::vector<double> angles;
  for (int k = 0; k < n; ++k) {
    const double dx = x[static_cast<size_t>(k)] - p[0], dy = y[static_cast<size_t>(k)] - p[1];
    const double rho = std::hypot(dx, dy);
    rss += (rho - p[2]) * (rho - p[2]);
    J.row(k) << -dx / rho, -dy / rho, -1.0;
    angles.push_back(std::atan2(dy, dx));
  }
  fit.circle_rms_m = std::sqrt(rss / n);
  fit.radius_m = std::abs(p[2]);
  fit.center = plane.centroid + p[0] * u + p[1] * v;
  std::sort(angles.begin(), angles.end());
  double largest_gap = angles.front() + 2.0 * kPi - angles.back();
  for (size_t k = 1; k < angles.size(); ++k)
    largest_gap = std::max(largest_gap, angles[k] - angles[k - 1]);
  fit.arc_deg = (2.0 * kPi - largest_gap) / kDeg;
  const double s2 =
      std::max(n > 3 ? rss / (n - 3) : 0.0, options.point_sigma_m * options.point_sigma_m);
  const Eigen::Matrix3d JtJ = J.transpose() * J;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(JtJ);
  const double lambda_min = eig.eigenvalues()[0];
  if (lambda_min > 1e-12 * eig.eigenvalues()[2]) {
    const Eigen::Matrix2d cov = (s2 * JtJ.inverse()).topLeftCorner<2, 2>();
    fit.center_sigma_m =
        std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvalues()[1]);
  } else {
    fit.center_sigma_m = 1e3;  // singular: reported as such below
  }
  // Axis orientation from the encoder: increasing angle turns counter-clockwise.
  double sense = 0.0;
  for (int k = 0; k + 1 < n; ++k) {
    const double dq =
        joint_angles_rad[static_cast<size_t>(k + 1)] - joint_angles_rad[static_cast<size_t>(k)];
    if (dq == 0.0) continue;
    const Eigen::Vector3d a = points[static_cast<size_t>(k)] - fit.center;
    const Eigen::Vector3d c = points[static_cast<size_t>(k + 1)] - fit.center;
    sense += (dq > 0 ? 1.0 : -1.0) * a.cross(c).dot(plane.normal);
  }
  if (sense == 0.0) {
    throw std::invalid_argument("circle fit: the joint angle does not change over the " +
                                std::to_string(n) + " readings, so the rotation sense is unknown");
  }
  fit.axis = sense > 0.0 ? plane.normal : Eigen::Vector3d(-plane.normal);
  // The arc the encoder says the joint turned: points scattered about one
  // place by noise can look like a wide arc about a tiny fitted "circle".
  const auto [q_lo, q_hi] = std::minmax_element(joint_angles_rad.begin(), joint_angles_rad.end());
  const double turned_deg = std::min(360.0, (*q_hi - *q_lo) / kDeg);
  if (fit.arc_deg < options.min_arc_deg) {
    fit.status = CircleFit::Status::kIllConditioned;
    fit.message = "arc of " + Fmt("%.1f", fit.arc_deg) + " deg with " + std::to_string(n) +
                  " points is shorter than " + Fmt("%.1f", options.min_arc_deg) +
                  " deg: the centre is known to only " + Fmt("%.3g", fit.center_sigma_m * 1e3) +
                  " mm (1 sigma)";
  } else if (turned_deg < options.min_arc_deg) {
    fit.status = CircleFit::Status::kIllConditioned;
    fit.message = "the joint turned only " + Fmt("%.3g", turned_deg) + " deg over the " +
                  std::to_string(n) + " readings (less than " + Fmt("%.1f", options.min_arc_deg) +
                  " deg): no circle can be fitted";
  } else if (fit.center_sigma_m > options.max_center_sigma_m) {
    fit.status = CircleFit::Status::kIllConditioned;
    fit.message = "centre sigma " + Fmt("%.3g", fit.center_sigma_m * 1e3) + " mm exceeds " +
                  Fmt("%.3g", options.max_center_sigma_m * 1e3) + " mm with " + std::to_string(n) +
                  " points over " + Fmt("%.1f", fit.arc_deg) + " deg";
  }
  return fit;
}

CirclePointChain ChainFromAxes(const std::vector<JointAxis>& axes_M, const Eigen::Isometry3d& X_MB,
                               const models::KinematicChain& nominal,
                               const Eigen::VectorXd& q_ref_rad) {
  const int n = nominal.num_joints();
  const std::vector<models::JointGeometry>& table = nominal.joints();
  if (table.empty())
    throw std::invalid_argument("ChainFromAxes: the nominal chain has no convention table");
  if (static_cast<int>(axes_M.size()) != n || q_ref_rad.size() != n) {
    throw std::invalid_argument("ChainFromAxes: " + std::to_string(axes_M.size()) + " axes and " +
                                std::to_string(q_ref_rad.size()) + " reference angles for " +
                                std::to_string(n) + " joints");
  }
  for (const models::JointGeometry& g : table) {
    if (g.convention == models::JointConvention::kModifiedDenavitHartenberg) {
      throw std::invalid_argument("ChainFromAxes: modified DH tables are not supported");
    }
  }
  // Frame 0.
  Frame f;
  f.z = axes_M[0].direction.normalized();
  f.origin = axes_M[0].point + (X_MB.translation() - axes_M[0].point).dot(f.z) * f.z;
  const Eigen::Vector3d xB = X_MB.linear().col(0);
  f.x = xB - xB.dot(f.z) * f.z;
  if (f.x.norm() < 1e-6)
    throw std::invalid_argument("ChainFromAxes: the base x axis is parallel to axis 1");
  f.x.normalize();
  CirclePointChain out;
  out.X_M0.linear().col(0) = f.x;
  out.X_M0.linear().col(1) = f.z.cross(f.x);
  out.X_M0.linear().col(2) = f.z;
  out.X_M0.translation() = f.origin;
  std::vector<models::JointGeometry> joints = table;
  for (int i = 0; i + 1 < n; ++i) {
    const Eigen::Vector3d zA = f.z;  // = axis i direction
    const Eigen::Vector3d zB = axes_M[static_cast<size_t>(i + 1)].direction.normalized();
    const Eigen::Vector3d pB = axes_M[static_cast<size_t>(i + 1)].point;
    models::JointGeometry& g = joints[static_cast<size_t>(i)];
    const models::JointGeometry& g0 = table[static_cast<size_t>(i)];
    Frame next;
    double theta = 0.0;
    if (g0.convention == models::JointConvention::kHayati) {
      // Axis i+1 crosses the plane through f.origin normal to zA at P.
      const double den = zB.dot(zA);
      if (std::abs(den) < 1e-6) {
        throw std::invalid_argument("ChainFromAxes: axes " + std::to_string(i + 1) + " and " +
                                    std::to_string(i + 2) +
                                    " are not nearly parallel (Hayati joint)");
      }
      const double s = (f.origin - pB).dot(zA) / den;
      const Eigen::Vector3d P = pB + s * zB;
      Eigen::Vector3d x = P - f.origin;
      const double a = x.norm();
      if (a < 1e-9)
        throw std::invalid_argument("ChainFromAxes: Hayati joint with a = 0 has no x direction");
      x /= a;
      const Eigen::Vector3d y = zA.cross(x);
      const double beta = std::asin(std::clamp(zB.dot(x), -1.0, 1.0));
      const double alpha = std::atan2(-zB.dot(y), zB.dot(zA));
      theta = std::atan2(f.x.cross(x).dot(zA), f.x.dot(x));
      Eigen::Matrix3d R;
      R.col(0) = x;
      R.col(1) = y;
      R.col(2) = zA;
      const Eigen::Matrix3d Rn = R * models::RotX(alpha).linear() * models::RotY(beta).linear();
      next.origin = P;
      next.x = Rn.col(0);
      next.z = Rn.col(2);
      g.d_m = 0.0;
      g.a_m = a;
      g.alpha_rad = alpha;
      g.beta_rad = beta;
    } else {
      const Eigen::Vector3d c = zA.cross(zB);
      if (c.norm() < 1e-6) {
        throw std::invalid_argument(
            "ChainFromAxes: axes " + std::to_string(i + 1) + " and " + std::to_string(i + 2) +
            " are parallel, so their DH common normal is undefined (use a Hayati joint)");
      }
      Eigen::Vector3d x = c.normalized();
      double alpha = std::atan2(c.dot(x), zA.dot(zB));
      const double alpha_flipped = std::atan2(-c.dot(x), zA.dot(zB));
      if (std::abs(WrapNear(alpha_flipped, g0.alpha_rad) - g0.alpha_rad) <
          std::abs(WrapNear(alpha, g0.alpha_rad) - g0.alpha_rad)) {
        x = -x;
        alpha = alpha_flipped;
      }
      // Closest points of axis i (through f.origin along zA) and axis i+1.
      const Eigen::Vector3d w = f.origin - pB;
      const double bb = zA.dot(zB), dd = zA.dot(w), ee = zB.dot(w);
      const double den = 1.0 - bb * bb;
      const double t = (bb * ee - dd) / den;
      const double s = (ee - bb * dd) / den;
      const Eigen::Vector3d footA = f.origin + t * zA;
      const Eigen::Vector3d footB = pB + s * zB;
      theta = std::atan2(f.x.cross(x).dot(zA), f.x.dot(x));
      g.d_m = t;
      g.a_m = (footB - footA).dot(x);
      g.alpha_rad = WrapNear(alpha, g0.alpha_rad);
      next.origin = footB;
      next.x = x;
      next.z = zB;
    }
    g.theta_offset_rad = WrapNear(theta - q_ref_rad[i], g0.theta_offset_rad);
    f = next;
  }
  out.chain = models::KinematicChain(joints, out.X_M0, nominal.X_NT());
  return out;
}

Eigen::Vector3d FitReflectorInFlange(const models::KinematicChain& chain,
                                     const std::vector<Eigen::VectorXd>& q,
                                     const std::vector<Eigen::Vector3d>& p_M) {
  if (q.size() != p_M.size() || q.empty()) {
    throw std::invalid_argument("FitReflectorInFlange: " + std::to_string(q.size()) +
                                " configurations and " + std::to_string(p_M.size()) + " points");
  }
  models::ChainData data = chain.MakeData();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < q.size(); ++k) {
    chain.ForwardKinematics(q[k], &data);
    sum += data.X_WT.inverse() * p_M[k];
  }
  return sum / static_cast<double>(q.size());
}

DistanceErrors PairwiseDistanceErrors(const std::vector<Eigen::Vector3d>& measured,
                                      const std::vector<Eigen::Vector3d>& model) {
  if (measured.size() != model.size() || measured.size() < 2) {
    throw std::invalid_argument("distance criterion: " + std::to_string(measured.size()) +
                                " measured and " + std::to_string(model.size()) +
                                " model points (need equal counts ≥ 2)");
  }
  DistanceErrors out;
  double sum = 0.0;
  for (size_t i = 0; i < measured.size(); ++i) {
    for (size_t j = i + 1; j < measured.size(); ++j) {
      const double e = std::abs((measured[i] - measured[j]).norm() - (model[i] - model[j]).norm());
      sum += e;
      out.max_m = std::max(out.max_m, e);
      ++out.pairs;
    }
  }
  out.average_m = sum / static_cast<double>(out.pairs);
  return out;
}

std::vector<Eigen::Vector3d> ModelPoints(const models::KinematicChain& chain,
                                         const std::vector<Eigen::VectorXd>& q,
                                         const Eigen::Vector3d& r_F) {
  models::ChainData data = chain.MakeData();
  std::vector<Eigen::Vector3d> out;
  out.reserve(q.size());
  for (const Eigen::VectorXd& qk : q) {
    chain.ForwardKinematics(qk, &data);
    out.push_back(data.X_WT * r_F);
  }
  return out;
}

std::string CirclePointResult::FullReport() const {
  std::ostringstream os;
  for (size_t j = 0; j < circles.size(); ++j) {
    const CircleFit& c = circles[j];
    os << Fmt("circle %.0f: %2.0f points over %6.1f deg, radius %8.3f mm",
              static_cast<double>(j + 1), c.num_points, c.arc_deg, c.radius_m * 1e3)
       << Fmt(", plane RMS %6.2f um, circle RMS %6.2f um, centre sigma %7.3f um",
              c.plane_rms_m * 1e6, c.circle_rms_m * 1e6, c.center_sigma_m * 1e6);
    if (c.status != CircleFit::Status::kOk) os << "  ILL-CONDITIONED: " << c.message;
    os << "\n";
  }
  return os.str();
}

CirclePointResult AnalyseCirclePoint(const std::vector<JointSweep>& sweeps,
                                     const Eigen::Isometry3d& X_MB,
                                     const models::KinematicChain& nominal,
                                     const CircleFitOptions& options) {
  const int n = nominal.num_joints();
  if (static_cast<int>(sweeps.size()) != n) {
    throw std::invalid_argument("circle point: " + std::to_string(sweeps.size()) + " sweeps for " +
                                std::to_string(n) + " joints");
  }
  CirclePointResult result;
  result.q_ref_rad = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd count = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) {
    const JointSweep& s = sweeps[static_cast<size_t>(j)];
    if (s.joint != j)
      throw std::invalid_argument("circle point: sweep " + std::to_string(j) + " is of joint " +
                                  std::to_string(s.joint + 1));
    if (s.q.size() != s.p_M.size()) throw std::invalid_argument("circle point: sweep sizes differ");
    std::vector<double> angles;
    for (const Eigen::VectorXd& q : s.q) {
      angles.push_back(q[j]);
      // Axis j's position depends on the joints before it only: q_ref_i is
      // joint i's mean while a later joint sweeps (the joints after the swept
      // one may be held anywhere).
      for (int i = 0; i < j; ++i) {
        result.q_ref_rad[i] += q[i];
        count[i] += 1.0;
      }
    }
    CircleFit fit;
    try {
      fit = FitCircle(s.p_M, angles, options);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("joint " + std::to_string(j + 1) + ": " + e.what());
    }
    if (fit.status != CircleFit::Status::kOk) result.well_conditioned = false;
    result.axes_M.push_back({fit.center, fit.axis});
    result.circles.push_back(fit);
  }
  for (int i = 0; i < n; ++i) {
    if (count[i] > 0) result.q_ref_rad[i] /= count[i];
  }
  result.model = ChainFromAxes(result.axes_M, X_MB, nominal, result.q_ref_rad);
  std::vector<Eigen::VectorXd> q;
  std::vector<Eigen::Vector3d> p;
  for (const JointSweep& s : sweeps) {
    q.insert(q.end(), s.q.begin(), s.q.end());
    p.insert(p.end(), s.p_M.begin(), s.p_M.end());
  }
  result.reflector_F = FitReflectorInFlange(result.model.chain, q, p);
  return result;
}

std::vector<TableRow> Table3Rows(const models::KinematicChain& chain) {
  const std::vector<models::JointGeometry>& t = chain.joints();
  const int n = static_cast<int>(t.size());
  std::vector<TableRow> rows;
  auto name = [](const char* field, int j) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%s%d", field, j + 1);
    return std::string(buf);
  };
  for (int j = 0; j + 1 < n; ++j) {
    if (t[static_cast<size_t>(j)].convention != models::JointConvention::kHayati) {
      rows.push_back({name("d", j), "mm", t[static_cast<size_t>(j)].d_m * 1e3});
    }
  }
  for (int j = 0; j + 1 < n; ++j)
    rows.push_back({name("theta", j), "deg", t[static_cast<size_t>(j)].theta_offset_rad / kDeg});
  for (int j = 0; j + 1 < n; ++j)
    rows.push_back({name("a", j), "mm", t[static_cast<size_t>(j)].a_m * 1e3});
  for (int j = 0; j + 1 < n; ++j)
    rows.push_back({name("alpha", j), "deg", t[static_cast<size_t>(j)].alpha_rad / kDeg});
  for (int j = 0; j + 1 < n; ++j) {
    if (t[static_cast<size_t>(j)].convention == models::JointConvention::kHayati) {
      rows.push_back({name("beta", j), "deg", t[static_cast<size_t>(j)].beta_rad / kDeg});
    }
  }
  return rows;
}

Eigen::Isometry3d FitFrameFromPoints(const std::vector<Eigen::Vector3d>& nominal_B,
                                     const std::vector<Eigen::Vector3d>& measured_M) {
  const size_t n = nominal_B.size();
  if (n < 3 || measured_M.size() != n) {
    throw std::invalid_argument("frame fit: " + std::to_string(n) + " nominal and " +
                                std::to_string(measured_M.size()) +
                                " measured points (need ≥ 3 each)");
  }
  Eigen::Vector3d cb = Eigen::Vector3d::Zero(), cm = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < n; ++k) {
    cb += nominal_B[k];
    cm += measured_M[k];
  }
  cb /= static_cast<double>(n);
  cm /= static_cast<double>(n);
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (size_t k = 0; k < n; ++k) H += (nominal_B[k] - cb) * (measured_M[k] - cm).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  if (svd.singularValues()[1] < 1e-9 * std::max(1.0, svd.singularValues()[0])) {
    throw std::invalid_argument("frame fit: the nests are collinear");
  }
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1.0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = svd.matrixV() * D * svd.matrixU().transpose();
  X.translation() = cm - X.linear() * cb;
  return X;
}

}  // namespace testbed::calib
