#include "walk/core/robot/robot_model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <urdf_model/model.h>

#include "walk/core/error.hpp"
#include "walk/core/robot/urdf_parse.hpp"
#include "walk/core/robot/urdf_to_kdl.hpp"

namespace walk {
namespace {

Eigen::Isometry3d toEigen(const KDL::Frame& frame) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      out.linear()(r, c) = frame.M(r, c);
    }
    out.translation()(r) = frame.p(r);
  }
  return out;
}

Eigen::Vector3d toEigen(const KDL::Vector& v) { return {v.x(), v.y(), v.z()}; }

// Mass, CoM and inertia about the CoM (link axes) of a KDL inertia given about the link origin.
struct MassProperties {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

MassProperties toMassProperties(const KDL::RigidBodyInertia& in) {
  MassProperties out;
  out.mass = in.getMass();
  out.com = toEigen(in.getCOG());
  const KDL::RotationalInertia about_origin = in.getRotationalInertia();
  Eigen::Matrix3d io;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      io(r, c) = about_origin.data[3 * r + c];
    }
  }
  // Parallel-axis theorem backwards: I_c = I_o - m (|c|^2 E - c c^T).
  const Eigen::Vector3d& c = out.com;
  out.inertia = io - out.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  return out;
}

// Add `part` (expressed in a frame placed at `placement` in the body frame) to `body`.
void merge(MassProperties& body, const MassProperties& part, const Eigen::Isometry3d& placement) {
  if (part.mass <= 0.0) {
    return;
  }
  const double mass = body.mass + part.mass;
  const Eigen::Vector3d part_com = placement * part.com;
  const Eigen::Vector3d com = (body.mass * body.com + part.mass * part_com) / mass;
  const auto shift = [](double m, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d& R = placement.linear();
  body.inertia = body.inertia + shift(body.mass, body.com - com) +
                 R * part.inertia * R.transpose() + shift(part.mass, part_com - com);
  body.mass = mass;
  body.com = com;
}

// Names of <joint> elements in document order (urdfdom keeps joints in a std::map).
std::vector<std::string> jointDocumentOrder(const std::string& xml) {
  static const std::regex joint_tag(R"(<joint\b[^>]*?\bname\s*=\s*["']([^"']+)["'])");
  std::vector<std::string> names;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), joint_tag); it != std::sregex_iterator();
       ++it) {
    const std::string name = (*it)[1].str();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      names.push_back(name);
    }
  }
  return names;
}

void checkInertial(const urdf::Link& link, const std::string& source) {
  if (!link.inertial) {
    throw Error(source + ": link '" + link.name +
                "' has no <inertial> (required for the base and every link moved by a joint)");
  }
  const auto& i = *link.inertial;
  const double values[] = {i.mass, i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz};
  for (double v : values) {
    if (!std::isfinite(v)) {
      throw Error(source + ": link '" + link.name + "': non-finite value in <inertial>");
    }
  }
  if (!(i.mass > 0.0)) {
    throw Error(source + ": link '" + link.name + "': mass must be positive, got " +
                std::to_string(i.mass));
  }
  Eigen::Matrix3d inertia;
  inertia << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
  const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  const double scale = std::max(1e-12, eig.cwiseAbs().maxCoeff());
  if (eig.minCoeff() < -1e-9 * scale) {
    throw Error(source + ": link '" + link.name + "': inertia matrix is not positive semi-definite");
  }
}

}  // namespace

/// Builds a RobotModel from urdfdom + KDL (the one place that knows both).
class RobotModelBuilder {
 public:
  static RobotModel build(const std::string& xml, const std::string& source, BaseType base_type) {
    const auto urdf_model = parseUrdf(xml, source);
    const KdlRobot kdl = urdfToKdl(*urdf_model, source);

    RobotModel model;
    model.name_ = urdf_model->getName();
    model.source_ = source;
    model.base_type_ = base_type;

    // Joint indices in document order of the actuated joints.
    std::map<std::string, int> joint_rank;
    for (const auto& name : jointDocumentOrder(xml)) {
      joint_rank.emplace(name, static_cast<int>(joint_rank.size()));
    }
    for (const auto& [name, joint] : urdf_model->joints_) {
      joint_rank.emplace(name, static_cast<int>(joint_rank.size()));  // not found by the scan
    }
    const auto rank = [&](const std::string& name) { return joint_rank.at(name); };

    const auto root = urdf_model->getRoot();
    if (root->inertial) {
      checkInertial(*root, source);
    }

    // Bodies in depth-first order (children by joint document order): parent before child.
    std::vector<MassProperties> mass_props;
    std::vector<std::pair<std::string, int>> actuated;  // (joint name, body)
    model.bodies_.push_back(Body{root->name, -1, -1, JointType::Revolute,
                                 Eigen::Isometry3d::Identity(), Eigen::Vector3d::UnitZ(), 0.0,
                                 Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()});
    mass_props.emplace_back();
    if (kdl.root_has_inertia) {
      mass_props[0] = toMassProperties(kdl.root_inertia);
    }
    model.frames_.push_back(Frame{root->name, 0, Eigen::Isometry3d::Identity()});

    const auto& segments = kdl.tree.getSegments();
    struct Pending {
      std::string link;
      int body;
      Eigen::Isometry3d placement;  // link frame in body frame
    };
    std::vector<Pending> stack{{root->name, 0, Eigen::Isometry3d::Identity()}};
    while (!stack.empty()) {
      const Pending current = stack.back();
      stack.pop_back();
      const auto& element = segments.at(current.link);
      std::vector<const KDL::TreeElement*> children;
      for (const auto& child : GetTreeElementChildren(element)) {
        children.push_back(&child->second);
      }
      std::sort(children.begin(), children.end(), [&](const auto* a, const auto* b) {
        return rank(GetTreeElementSegment(*a).getJoint().getName()) <
               rank(GetTreeElementSegment(*b).getJoint().getName());
      });
      // Push in reverse so the first child is expanded first.
      for (auto it = children.rbegin(); it != children.rend(); ++it) {
        const KDL::Segment& segment = GetTreeElementSegment(**it);
        const KDL::Joint& joint = segment.getJoint();
        const Eigen::Isometry3d tip = toEigen(segment.getFrameToTip());
        const MassProperties props = toMassProperties(segment.getInertia());
        const auto& link = *urdf_model->getLink(segment.getName());
        if (joint.getType() == KDL::Joint::None) {
          const Eigen::Isometry3d placement = current.placement * tip;
          merge(mass_props[static_cast<std::size_t>(current.body)], props, placement);
          model.frames_.push_back(Frame{segment.getName(), current.body, placement});
          stack.push_back({segment.getName(), current.body, placement});
          continue;
        }
        checkInertial(link, source);
        Body body;
        body.name = segment.getName();
        body.parent = current.body;
        body.origin = current.placement * tip;
        // KDL gives the axis in the parent link frame; walk keeps it in the joint (child) frame.
        body.axis = tip.linear().transpose() * toEigen(joint.JointAxis()).normalized();
        body.type = joint.getType() == KDL::Joint::TransAxis ? JointType::Prismatic
                                                            : JointType::Revolute;
        const auto& urdf_joint = *urdf_model->getJoint(joint.getName());
        if (urdf_joint.type == urdf::Joint::CONTINUOUS) {
          body.type = JointType::Continuous;
        }
        const int body_index = static_cast<int>(model.bodies_.size());
        model.bodies_.push_back(body);
        mass_props.push_back(props);
        actuated.emplace_back(joint.getName(), body_index);
        model.frames_.push_back(Frame{segment.getName(), body_index, Eigen::Isometry3d::Identity()});
        stack.push_back({segment.getName(), body_index, Eigen::Isometry3d::Identity()});
      }
    }

    // Joint indices: document order.
    std::sort(actuated.begin(), actuated.end(),
              [&](const auto& a, const auto& b) { return rank(a.first) < rank(b.first); });
    model.joint_body_.resize(actuated.size());
    for (std::size_t j = 0; j < actuated.size(); ++j) {
      const auto& [name, body_index] = actuated[j];
      Body& body = model.bodies_[static_cast<std::size_t>(body_index)];
      body.joint = static_cast<int>(j);
      model.joint_body_[j] = body_index;
      model.joint_names_.push_back(name);
      model.joint_types_.push_back(body.type);
      JointLimits limits;
      const auto& urdf_joint = *urdf_model->getJoint(name);
      if (urdf_joint.limits) {
        if (body.type != JointType::Continuous) {
          limits.lower = urdf_joint.limits->lower;
          limits.upper = urdf_joint.limits->upper;
        }
        if (urdf_joint.limits->velocity > 0.0) {
          limits.velocity = urdf_joint.limits->velocity;
        }
        if (urdf_joint.limits->effort > 0.0) {
          limits.effort = urdf_joint.limits->effort;
        }
      }
      if (limits.lower > limits.upper) {
        throw Error(source + ": joint '" + name + "': lower limit exceeds upper limit");
      }
      model.joint_limits_.push_back(limits);
    }

    for (std::size_t b = 0; b < model.bodies_.size(); ++b) {
      model.bodies_[b].mass = mass_props[b].mass;
      model.bodies_[b].com = mass_props[b].com;
      model.bodies_[b].inertia = mass_props[b].inertia;
      model.total_mass_ += mass_props[b].mass;
    }
    if (base_type == BaseType::Floating && !(model.bodies_[0].mass > 0.0)) {
      throw Error(source + ": the floating base (link '" + root->name +
                  "' and the links fixed to it) has no <inertial> mass");
    }
    if (!(model.total_mass_ > 0.0)) {
      throw Error(source + ": robot has no mass");
    }
    findLegs(model, *urdf_model);
    return model;
  }

 private:
  // Legs: leaf links reached through at least one actuated joint, one per end body, none whose
  // body is an ancestor of another leg's body; ordered by their first joint index.
  static void findLegs(RobotModel& model, const urdf::ModelInterface& urdf_model) {
    const auto is_ancestor = [&](int ancestor, int body) {
      for (int b = model.bodies_[static_cast<std::size_t>(body)].parent; b >= 0;
           b = model.bodies_[static_cast<std::size_t>(b)].parent) {
        if (b == ancestor) {
          return true;
        }
      }
      return false;
    };
    std::map<int, int> foot_of_body;  // end body -> frame index
    const auto preference = [](const std::string& name) {
      if (name.find("sole") != std::string::npos) return 0;
      if (name.find("foot") != std::string::npos) return 1;
      return 2;
    };
    for (std::size_t f = 0; f < model.frames_.size(); ++f) {
      const Frame& frame = model.frames_[f];
      if (!urdf_model.getLink(frame.name)->child_links.empty() || frame.body == 0) {
        continue;
      }
      auto [it, inserted] = foot_of_body.emplace(frame.body, static_cast<int>(f));
      if (!inserted &&
          preference(frame.name) < preference(model.frames_[static_cast<std::size_t>(it->second)].name)) {
        it->second = static_cast<int>(f);
      }
    }
    for (const auto& [body, frame] : foot_of_body) {
      bool inner = false;
      for (const auto& [other, unused] : foot_of_body) {
        inner = inner || (other != body && is_ancestor(body, other));
      }
      if (inner) {
        continue;
      }
      Leg leg;
      leg.foot = frame;
      leg.foot_frame = model.frames_[static_cast<std::size_t>(frame)].name;
      for (int b = body; b > 0; b = model.bodies_[static_cast<std::size_t>(b)].parent) {
        leg.joints.push_back(model.bodies_[static_cast<std::size_t>(b)].joint);
      }
      std::reverse(leg.joints.begin(), leg.joints.end());
      model.legs_.push_back(leg);
    }
    std::sort(model.legs_.begin(), model.legs_.end(),
              [](const Leg& a, const Leg& b) { return a.joints.front() < b.joints.front(); });
  }
};

RobotModel RobotModel::fromUrdfFile(const std::string& path, BaseType base) {
  return RobotModelBuilder::build(readTextFile(path), path, base);
}

RobotModel RobotModel::fromUrdfString(const std::string& xml, const std::string& source,
                                      BaseType base) {
  return RobotModelBuilder::build(xml, source, base);
}

namespace {
template <typename Get>
Eigen::VectorXd collect(const std::vector<JointLimits>& limits, Get get) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(limits.size()));
  for (std::size_t j = 0; j < limits.size(); ++j) {
    out(static_cast<Eigen::Index>(j)) = get(limits[j]);
  }
  return out;
}
}  // namespace

Eigen::VectorXd RobotModel::lowerPositionLimits() const {
  return collect(joint_limits_, [](const JointLimits& l) { return l.lower; });
}
Eigen::VectorXd RobotModel::upperPositionLimits() const {
  return collect(joint_limits_, [](const JointLimits& l) { return l.upper; });
}
Eigen::VectorXd RobotModel::effortLimits() const {
  return collect(joint_limits_, [](const JointLimits& l) { return l.effort; });
}
Eigen::VectorXd RobotModel::velocityLimits() const {
  return collect(joint_limits_, [](const JointLimits& l) { return l.velocity; });
}

int RobotModel::jointIndex(const std::string& joint_name) const {
  const auto it = std::find(joint_names_.begin(), joint_names_.end(), joint_name);
  if (it == joint_names_.end()) {
    throw Error(source_ + ": no actuated joint named '" + joint_name + "'");
  }
  return static_cast<int>(it - joint_names_.begin());
}

bool RobotModel::hasFrame(const std::string& link_name) const {
  return std::any_of(frames_.begin(), frames_.end(),
                     [&](const Frame& f) { return f.name == link_name; });
}

int RobotModel::frameIndex(const std::string& link_name) const {
  for (std::size_t f = 0; f < frames_.size(); ++f) {
    if (frames_[f].name == link_name) {
      return static_cast<int>(f);
    }
  }
  throw Error(source_ + ": no link named '" + link_name + "'");
}

}  // namespace walk
