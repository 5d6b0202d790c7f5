#include "walk/core/robot/robot_model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <urdf_model/model.h>

#include "walk/core/error.hpp"
#include "walk/core/text/number_text.hpp"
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

std::string shortest(double v) {
  char text[text::kNumberTextMax];
  return std::string(text, text::writeShortest(text, v));
}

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

}  // namespace

/// Builds a RobotModel from urdfdom + KDL (the one place that knows both).
class RobotModelBuilder {
 public:
  static RobotModel build(const std::string& xml, const std::string& source, BaseType base_type,
                          const LegsConfig& legs) {
    const UrdfDocument document = parseUrdfDocument(xml, source);
    const auto& urdf_model = document.model;
    const KdlRobot kdl = urdfToKdl(*urdf_model, source);

    RobotModel model;
    model.name_ = urdf_model->getName();
    model.source_ = source;
    model.base_type_ = base_type;

    // Joint indices in document order of the <joint> elements (fixed joints rank too: they
    // order the children of a link).
    std::map<std::string, int> joint_rank;
    for (const auto& name : document.joint_elements) {
      joint_rank.emplace(name, static_cast<int>(joint_rank.size()));
    }
    for (const auto& [name, joint] : urdf_model->joints_) {
      joint_rank.emplace(name, static_cast<int>(joint_rank.size()));  // not reached (none)
    }
    const auto rank = [&](const std::string& name) { return joint_rank.at(name); };

    const auto root = urdf_model->getRoot();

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
        if (joint.getType() == KDL::Joint::None) {
          const Eigen::Isometry3d placement = current.placement * tip;
          merge(mass_props[static_cast<std::size_t>(current.body)], props, placement);
          model.frames_.push_back(Frame{segment.getName(), current.body, placement});
          stack.push_back({segment.getName(), current.body, placement});
          continue;
        }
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
    // A link moved by a joint may be massless (an intermediate link of a multi-axis joint), but
    // every joint must move some mass, or the mass matrix is singular.
    std::vector<double> subtree_mass(model.bodies_.size());
    for (std::size_t b = model.bodies_.size(); b-- > 0;) {
      subtree_mass[b] += model.bodies_[b].mass;
      if (b > 0) {
        if (!(subtree_mass[b] > 0.0)) {
          const Body& body = model.bodies_[b];
          throw Error(source + ": link '" + body.name + "' is moved by joint '" +
                      model.joint_names_[static_cast<std::size_t>(body.joint)] +
                      "' but neither it nor the links it carries have mass (<inertial> missing "
                      "or zero)");
        }
        subtree_mass[static_cast<std::size_t>(model.bodies_[b].parent)] += subtree_mass[b];
      }
    }
    if (base_type == BaseType::Floating && !(model.bodies_[0].mass > 0.0)) {
      throw Error(source + ": the floating base (link '" + root->name +
                  "' and the links fixed to it) has no <inertial> mass");
    }
    if (!(model.total_mass_ > 0.0)) {
      throw Error(source + ": robot has no mass");
    }
    findLegs(model, *urdf_model, legs);
    return model;
  }

 private:
  // Nominal stance, then the legs (named in the config, or detected) in walk's leg order.
  static void findLegs(RobotModel& model, const urdf::ModelInterface& urdf_model,
                       const LegsConfig& config) {
    const std::string& config_source = config.source.empty() ? model.source_ : config.source;
    // Nominal stance: the config's joint positions, other joints 0, within the limits.
    model.nominal_q_ = Eigen::VectorXd::Zero(model.nq());
    for (const auto& [name, value] : config.stance) {
      const auto it = std::find(model.joint_names_.begin(), model.joint_names_.end(), name);
      if (it == model.joint_names_.end()) {
        throw Error(config_source + ": stance: no actuated joint '" + name + "' in " +
                    model.source_);
      }
      const auto j = static_cast<std::size_t>(it - model.joint_names_.begin());
      const JointLimits& limits = model.joint_limits_[j];
      if (value < limits.lower || value > limits.upper) {
        throw Error(config_source + ": stance." + name + ": " + shortest(value) +
                    " is outside the joint limits [" + shortest(limits.lower) + ", " +
                    shortest(limits.upper) + "]");
      }
      model.nominal_q_(static_cast<Eigen::Index>(j)) = value;
    }
    for (std::size_t j = 0; j < model.joint_limits_.size(); ++j) {
      if (config.stance.count(model.joint_names_[j]) == 0) {
        const JointLimits& limits = model.joint_limits_[j];
        model.nominal_q_(static_cast<Eigen::Index>(j)) = std::clamp(0.0, limits.lower, limits.upper);
      }
    }
    model.nominal_base_height_ = config.base_height;

    // Frame positions in the base frame at the nominal stance (forwardKinematics() without a
    // RobotData, whose nv x nv buffers a chain of thousands of links does not need here).
    std::vector<Eigen::Isometry3d> body_pose(model.bodies_.size(), Eigen::Isometry3d::Identity());
    for (std::size_t b = 1; b < model.bodies_.size(); ++b) {
      const Body& body = model.bodies_[b];
      const double qj = model.nominal_q_(body.joint);
      Eigen::Isometry3d& pose = body_pose[b];
      pose = body_pose[static_cast<std::size_t>(body.parent)] * body.origin;
      if (body.type == JointType::Prismatic) {
        pose.translation() += pose.linear() * (body.axis * qj);
      } else {
        pose.linear() = pose.linear() * Eigen::AngleAxisd(qj, body.axis).toRotationMatrix();
      }
    }
    const auto position = [&](int frame) -> Eigen::Vector3d {
      const Frame& f = model.frames_[static_cast<std::size_t>(frame)];
      return body_pose[static_cast<std::size_t>(f.body)] * f.placement.translation();
    };
    const auto make_leg = [&](int frame, double sole_length, double sole_width) {
      Leg leg;
      leg.foot = frame;
      leg.foot_frame = model.frames_[static_cast<std::size_t>(frame)].name;
      leg.sole_length = sole_length;
      leg.sole_width = sole_width;
      for (int b = model.frames_[static_cast<std::size_t>(frame)].body; b > 0;
           b = model.bodies_[static_cast<std::size_t>(b)].parent) {
        leg.joints.push_back(model.bodies_[static_cast<std::size_t>(b)].joint);
        leg.bodies.push_back(b);
      }
      std::reverse(leg.joints.begin(), leg.joints.end());
      std::reverse(leg.bodies.begin(), leg.bodies.end());
      return leg;
    };

    std::vector<Leg> legs;
    if (!config.feet.empty()) {
      for (const FootSpec& foot : config.feet) {
        if (!model.hasFrame(foot.frame)) {
          throw Error(config_source + ": feet: no link named '" + foot.frame + "' in " +
                      model.source_);
        }
        const int frame = model.frameIndex(foot.frame);
        if (model.frames_[static_cast<std::size_t>(frame)].body == 0) {
          throw Error(config_source + ": feet: link '" + foot.frame +
                      "' is fixed to the base (a foot is moved by at least one joint)");
        }
        legs.push_back(make_leg(frame, foot.sole_length, foot.sole_width));
      }
    } else {
      legs = detectLegs(model, urdf_model, position, make_leg);
    }

    // walk's leg order: biped right, left; quadruped FR, FL, HR, HL (base frame, nominal stance).
    const auto y_of = [&](const Leg& leg) { return position(leg.foot).y(); };
    const auto x_of = [&](const Leg& leg) { return position(leg.foot).x(); };
    if (legs.size() == 2) {
      std::stable_sort(legs.begin(), legs.end(),
                       [&](const Leg& a, const Leg& b) { return y_of(a) < y_of(b); });
    } else if (legs.size() == 4) {
      std::stable_sort(legs.begin(), legs.end(),
                       [&](const Leg& a, const Leg& b) { return x_of(a) > x_of(b); });
      for (auto pair = legs.begin(); pair != legs.end(); pair += 2) {
        std::stable_sort(pair, pair + 2,
                         [&](const Leg& a, const Leg& b) { return y_of(a) < y_of(b); });
      }
    }
    model.legs_ = std::move(legs);
  }

  // Default feet: the leaf links reached through an actuated joint (one per end body, a name
  // with "sole", then "foot" preferred; none whose body is an ancestor of another's), of which
  // those lowest in the nominal stance: within max(2 cm, a quarter of the base height above the
  // lowest) of the lowest. Ordered by their first joint index.
  template <typename Position, typename MakeLeg>
  static std::vector<Leg> detectLegs(const RobotModel& model, const urdf::ModelInterface& urdf_model,
                                     const Position& position, const MakeLeg& make_leg) {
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
    // End bodies only: a leaf on a body that carries another leg's body is not a foot.
    std::vector<int> candidates;
    for (const auto& [body, frame] : foot_of_body) {
      bool inner = false;
      for (const auto& [other, unused] : foot_of_body) {
        inner = inner || (other != body && is_ancestor(body, other));
      }
      if (!inner) {
        candidates.push_back(frame);
      }
    }
    std::vector<Leg> legs;
    if (candidates.empty()) {
      return legs;
    }
    double lowest = std::numeric_limits<double>::infinity();
    for (int frame : candidates) {
      lowest = std::min(lowest, position(frame).z());
    }
    const double tolerance = std::max(0.02, 0.25 * std::abs(lowest));
    for (int frame : candidates) {
      if (position(frame).z() <= lowest + tolerance) {
        legs.push_back(make_leg(frame, 0.0, 0.0));
      }
    }
    std::sort(legs.begin(), legs.end(),
              [](const Leg& a, const Leg& b) { return a.joints.front() < b.joints.front(); });
    return legs;
  }
};

RobotModel RobotModel::fromUrdfFile(const std::string& path, BaseType base) {
  const std::string legs_path = legsConfigPath(path);
  if (std::ifstream(legs_path).good()) {
    return fromUrdfFile(path, base, loadLegsConfig(legs_path));
  }
  return RobotModelBuilder::build(readTextFile(path), path, base, LegsConfig{});
}

RobotModel RobotModel::fromUrdfFile(const std::string& path, BaseType base, const LegsConfig& legs) {
  return RobotModelBuilder::build(readTextFile(path), path, base, legs);
}

RobotModel RobotModel::fromUrdfString(const std::string& xml, const std::string& source,
                                      BaseType base) {
  return RobotModelBuilder::build(xml, source, base, LegsConfig{});
}

RobotModel RobotModel::fromUrdfString(const std::string& xml, const std::string& source,
                                      BaseType base, const LegsConfig& legs) {
  return RobotModelBuilder::build(xml, source, base, legs);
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

int RobotModel::maxLegJoints() const {
  std::size_t longest = 0;
  for (const Leg& leg : legs_) {
    longest = std::max(longest, leg.joints.size());
  }
  return static_cast<int>(longest);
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
