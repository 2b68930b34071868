#include "models/description/urdf_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>

#include <Eigen/Geometry>
#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "models/description/element_names.h"
#include "models/description/text_file.h"

namespace testbed::models {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// urdfdom reports why a file does not parse through console_bridge: the
// last error it logs becomes the message (console_bridge's handler is
// global, hence the lock).
class LastError : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*file*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) last = text;
  }
  std::string last;
};

// Lines of the <joint> and <link> elements by name, for messages (urdfdom
// keeps none). tinyxml2 counts lines from 1.
struct ElementLines {
  std::map<std::string, int> joints, links;
  int Joint(const std::string& name) const {
    const auto it = joints.find(name);
    return it == joints.end() ? 0 : it->second;
  }
  int Link(const std::string& name) const {
    const auto it = links.find(name);
    return it == links.end() ? 0 : it->second;
  }
};

ElementLines FindLines(const std::string& text) {
  ElementLines lines;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) return lines;
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return lines;
  for (const char* kind : {"joint", "link"}) {
    for (const tinyxml2::XMLElement* e = robot->FirstChildElement(kind); e != nullptr;
         e = e->NextSiblingElement(kind)) {
      const char* name = e->Attribute("name");
      if (name == nullptr) continue;
      (std::string(kind) == "joint" ? lines.joints : lines.links)[name] = e->GetLineNum();
    }
  }
  return lines;
}

[[noreturn]] void Fail(const std::string& path, int line, const std::string& what) {
  throw RobotFileError(path + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what);
}

// The joints' parent → child links must form a tree before urdfdom sees
// them: it links a joint whose child is its parent, or a cycle of joints,
// into shared pointers that own each other, refuses the file and leaks them.
// Checked on the XML (tinyxml2), each refusal at the joint's line. A file
// that is not well-formed XML is refused here too (urdfdom's own parser
// reads some such files, into the same traps).
void CheckJointTree(const std::string& path, const std::string& text) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    Fail(path, doc.ErrorLineNum(), std::string("not well-formed XML: ") + doc.ErrorStr());
  }
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return;
  std::map<std::string, std::pair<std::string, int>> parent_of;  // child → (parent, line)
  for (const tinyxml2::XMLElement* joint = robot->FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const tinyxml2::XMLElement* parent = joint->FirstChildElement("parent");
    const tinyxml2::XMLElement* child = joint->FirstChildElement("child");
    const char* parent_link = parent ? parent->Attribute("link") : nullptr;
    const char* child_link = child ? child->Attribute("link") : nullptr;
    if (parent_link == nullptr || child_link == nullptr) continue;  // urdfdom's message
    const int line = joint->GetLineNum();
    const char* name = joint->Attribute("name");
    const std::string joint_name = QuotedName(name ? name : "");
    if (std::string(parent_link) == child_link) {
      Fail(path, line,
           "joint " + joint_name + ": its child link is its parent link " + QuotedName(child_link));
    }
    const auto [it, inserted] = parent_of.emplace(child_link, std::make_pair(parent_link, line));
    if (!inserted) {
      Fail(path, line,
           "joint " + joint_name + ": link " + QuotedName(child_link) +
               " is already the child of the joint at line " + std::to_string(it->second.second) +
               " (a link has one parent)");
    }
  }
  // With one parent per link, a cycle is a walk up that comes back.
  for (const auto& [start, unused] : parent_of) {
    std::string link = start;
    for (size_t steps = 0; steps <= parent_of.size(); ++steps) {
      const auto up = parent_of.find(link);
      if (up == parent_of.end()) break;
      link = up->second.first;
      if (link == start) {
        Fail(path, up->second.second,
             "the joints form a cycle through link " + QuotedName(start) + " (a URDF is a tree)");
      }
    }
  }
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  X.linear() = q.normalized().toRotationMatrix();
  return X;
}

// A rotation whose z axis is `axis` (unit): identity for +z, a half turn
// about x for −z, else the smallest rotation from z onto it. Rot(axis, q) =
// R · Rz(q) · Rᵀ for any such R.
Eigen::Matrix3d ZOnto(const Eigen::Vector3d& axis) {
  if (axis == Eigen::Vector3d::UnitZ()) return Eigen::Matrix3d::Identity();
  if (axis == -Eigen::Vector3d::UnitZ()) {
    return Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  }
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
}

double Positive(double x) { return x > 0.0 ? x : kNaN; }

// The link's mass plus that of every link fixed to it: what joint i moves
// as one body. A link without <inertial> (a frame such as tool0) weighs
// nothing; NaN if all of them do.
double RigidMass(const urdf::Link& link) {
  double mass = link.inertial && link.inertial->mass > 0.0 ? link.inertial->mass : 0.0;
  for (size_t c = 0; c < link.child_joints.size(); ++c) {
    if (link.child_joints[c]->type != urdf::Joint::FIXED) continue;
    mass += RigidMass(*link.child_links[c]);
  }
  return mass;
}

void CollectLeaves(const urdf::Link& link, std::vector<std::string>* leaves) {
  if (link.child_links.empty()) leaves->push_back(link.name);
  for (const auto& child : link.child_links) CollectLeaves(*child, leaves);
}

const char* TypeName(int type) {
  switch (type) {
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    default:
      return "unknown";
  }
}

}  // namespace

UrdfChain ReadUrdfChain(const std::string& path, const UrdfChainOptions& options) {
  std::string text, why;
  if (!ReadSmallTextFile(path, &text, &why)) Fail(path, 0, why);
  CheckJointTree(path, text);
  urdf::ModelInterfaceSharedPtr model;
  std::string parse_error;
  {
    static std::mutex console_lock;
    const std::lock_guard<std::mutex> hold(console_lock);
    LastError errors;
    console_bridge::useOutputHandler(&errors);
    model = urdf::parseURDF(text);
    console_bridge::restorePreviousOutputHandler();
    parse_error = errors.last;
  }
  if (!model) {
    Fail(path, 0, "not a URDF urdfdom reads" + (parse_error.empty() ? "" : ": " + parse_error));
  }
  const ElementLines lines = FindLines(text);

  UrdfChain out;
  out.base_link = options.base_link.empty() ? model->getRoot()->name : options.base_link;
  const urdf::LinkConstSharedPtr base = model->getLink(out.base_link);
  if (!base) Fail(path, 0, "no link '" + out.base_link + "' (urdf.base_link)");
  if (!IsElementName(out.base_link)) {
    Fail(path, lines.Link(out.base_link),
         std::string("base link: expected a name of ") + kElementNameRule + ", got " +
             QuotedName(out.base_link));
  }
  out.tip_link = options.tip_link;
  if (out.tip_link.empty()) {
    std::vector<std::string> leaves;
    CollectLeaves(*base, &leaves);
    if (leaves.size() != 1) {
      std::string list;
      for (const std::string& l : leaves) list += (list.empty() ? "" : ", ") + l;
      Fail(path, 0,
           "several tips below '" + out.base_link + "' (" + list +
               "): name the flange's link with urdf.tip_link");
    }
    out.tip_link = leaves.front();
  }
  urdf::LinkConstSharedPtr link = model->getLink(out.tip_link);
  if (!link) Fail(path, 0, "no link '" + out.tip_link + "' (urdf.tip_link)");

  // From the tip up to the base, then reversed.
  std::vector<urdf::JointConstSharedPtr> path_joints;
  while (link->name != out.base_link) {
    if (!link->parent_joint) {
      Fail(path, lines.Link(out.tip_link),
           "link '" + out.tip_link + "' is not below link '" + out.base_link + "'");
    }
    path_joints.push_back(link->parent_joint);
    link = model->getLink(link->parent_joint->parent_link_name);
  }
  std::reverse(path_joints.begin(), path_joints.end());

  std::vector<Eigen::Isometry3d> before, after;
  std::vector<double> q_min, q_max, dq_max, tau_max, masses;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed joints since the last joint
  for (const urdf::JointConstSharedPtr& joint : path_joints) {
    const int line = lines.Joint(joint->name);
    for (const std::string& name : {joint->name, joint->child_link_name}) {
      if (!IsElementName(name)) {
        Fail(path, line,
             "joint " + QuotedName(joint->name) + ": expected names of " + kElementNameRule +
                 ", got " + QuotedName(name));
      }
    }
    const Eigen::Isometry3d origin = ToIsometry(joint->parent_to_joint_origin_transform);
    // Beyond 10 km a number is a typo, and sums of such overflow (a
    // description's lengths, each within 1 km, give origins well inside).
    if (!origin.matrix().allFinite() || origin.translation().cwiseAbs().maxCoeff() > 1e4) {
      Fail(path, line,
           "joint " + QuotedName(joint->name) +
               ": expected an <origin> of finite numbers, within 10 km");
    }
    if (joint->type == urdf::Joint::FIXED) {
      pending = pending * origin;
      continue;
    }
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS) {
      Fail(path, line,
           "joint '" + joint->name + "' is " + TypeName(joint->type) +
               ": the chain takes revolute, continuous and fixed joints");
    }
    if (joint->mimic) {
      Fail(path, line,
           "joint '" + joint->name + "' mimics '" + joint->mimic->joint_name +
               "': a chain joint must be driven on its own");
    }
    const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    if (!(axis.norm() > 1e-12)) Fail(path, line, "joint '" + joint->name + "' has a zero axis");
    const Eigen::Matrix3d R = ZOnto(axis.normalized());
    Eigen::Isometry3d b = pending * origin;
    b.linear() = b.linear() * R;
    Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
    a.linear() = R.transpose();
    before.push_back(b);
    after.push_back(a);
    pending = Eigen::Isometry3d::Identity();

    const bool ranged = joint->type == urdf::Joint::REVOLUTE && joint->limits;
    if (ranged && !(std::isfinite(joint->limits->lower) && std::isfinite(joint->limits->upper) &&
                    joint->limits->lower <= joint->limits->upper)) {
      Fail(path, line,
           "joint " + QuotedName(joint->name) + ": expected <limit> lower <= upper, both finite");
    }
    q_min.push_back(ranged ? joint->limits->lower : kNaN);
    q_max.push_back(ranged ? joint->limits->upper : kNaN);
    dq_max.push_back(joint->limits ? Positive(joint->limits->velocity) : kNaN);
    tau_max.push_back(joint->limits ? Positive(joint->limits->effort) : kNaN);
    const double mass = RigidMass(*model->getLink(joint->child_link_name));
    masses.push_back(mass > 0.0 ? mass : kNaN);
    out.joint_names.push_back(joint->name);
    out.link_names.push_back(joint->child_link_name);
    out.joint_lines.push_back(line);
  }
  if (before.empty()) {
    Fail(path, 0,
         "no revolute or continuous joint between '" + out.base_link + "' and '" + out.tip_link +
             "'");
  }
  const size_t n = before.size();
  out.chain = KinematicChain::FromTransforms(std::move(before), std::move(after),
                                             std::vector<double>(n, 0.0),
                                             Eigen::Isometry3d::Identity(), pending);
  const auto vector = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  };
  out.q_min_rad = vector(q_min);
  out.q_max_rad = vector(q_max);
  out.dq_max_rad_s = vector(dq_max);
  out.tau_max_Nm = vector(tau_max);
  out.link_masses_kg = vector(masses);
  return out;
}

}  // namespace testbed::models
