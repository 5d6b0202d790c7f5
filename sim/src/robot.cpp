#include "walk/sim/robot.hpp"

#include <ode/ode.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "ode_context.hpp"
#include "urdf_scan.hpp"
#include "walk/core/error.hpp"
#include "world_impl.hpp"

namespace walk::sim {

std::string actuatorModeName(ActuatorMode mode) {
  return mode == ActuatorMode::Servo ? "servo" : "torque";
}

ActuatorMode actuatorModeFromName(const std::string& name) {
  if (name == "servo") return ActuatorMode::Servo;
  if (name == "torque") return ActuatorMode::Torque;
  throw Error("actuation: expected one of servo, torque; got '" + name + "'");
}

JointCommand JointCommand::zero(const Eigen::VectorXd& q_ref) {
  const Eigen::Index n = q_ref.size();
  JointCommand c;
  c.tau = Eigen::VectorXd::Zero(n);
  c.q = q_ref;
  c.qd = Eigen::VectorXd::Zero(n);
  c.kp = Eigen::VectorXd::Zero(n);
  c.kd = Eigen::VectorXd::Zero(n);
  return c;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

double wrapToPi(double a) { return std::remainder(a, 2.0 * M_PI); }

// Joints closer than this to a position stop get no motor warm start [rad or m].
constexpr double kStopMargin = 0.02;

// A collision shape of a body: kind, dimensions and pose in the body link frame.
struct ShapeSpec {
  enum Kind { Box, Sphere, Cylinder, Capsule } kind = Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box edges / (radius, length, -)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

}  // namespace

// ---- Impl -------------------------------------------------------------------------------

struct Robot::Impl final : StepHook {
  struct BodyInfo {
    dBodyID id = nullptr;
    std::string link;        // the link owning the body frame
    int parent = -1;         // parent body, -1 for the base
    int joint = -1;          // joint moving this body, -1 for the base
    double mass = 0.0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();      // in the body link frame
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about com, body link axes
    Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // scratch while merging
    std::vector<ShapeSpec> shapes;
    std::vector<dGeomID> geoms;
    BodySensor* sensor = nullptr;
    double urdf_mass = 0.0;  // mass before RobotConfig::mass_scale
    int link_index = 0;      // index of `link` in links
    bool foot = false;       // the body of a foot link
  };
  struct JointInfo {
    std::string name;
    JointType type = JointType::Revolute;
    dJointID id = nullptr;
    int body = -1;  // child body
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent body link -> child link
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();            // child link frame, unit
    double damping = 0.0, friction = 0.0;
    dJointFeedback feedback{};
    Eigen::Vector3d lever = Eigen::Vector3d::Zero();  // child CoM - anchor before the step
    Eigen::Vector3d axis_w = Eigen::Vector3d::UnitZ();  // world axis before the step
    // QuickStep warm start (hinges): the joint's constraint wrench on the child at the end of
    // the last step, world: force at the anchor, torque perpendicular to the axis, and the
    // torque along the axis (motor); applied as external forces before the next step.
    Eigen::Vector3d warm_force = Eigen::Vector3d::Zero();
    Eigen::Vector3d warm_torque = Eigen::Vector3d::Zero();
    double warm_motor = 0.0;
    // What beforeStep() applied this step (added back to the solver's correction afterwards).
    Eigen::Vector3d applied_force = Eigen::Vector3d::Zero();
    Eigen::Vector3d applied_torque = Eigen::Vector3d::Zero();
    double applied_motor = 0.0;
    // Hinge stops: ODE reads a hinge angle wrapped into one turn, so a hinge with finite
    // limits gets its stops re-expressed in that wrapped angle whenever the whole turns
    // between the unwrapped q and it change (stop_turns: those of the stops set in ODE).
    bool has_stops = false;
    double ode_angle = 0.0;  // ODE's (wrapped) hinge angle at the last readJoints()
    double stop_turns = 0.0;
  };
  struct LinkInfo {
    std::string name;
    int body = 0;
    Eigen::Isometry3d in_body = Eigen::Isometry3d::Identity();  // body link frame -> link frame
  };

  World* world = nullptr;
  World::Impl* w = nullptr;
  RobotConfig config;
  std::string name;
  std::vector<BodyInfo> bodies;
  std::vector<JointInfo> joints;  // joint index order (document order)
  std::vector<LinkInfo> links;
  std::map<std::string, int> link_index, joint_index;
  std::vector<std::string> link_names, joint_names;
  Eigen::VectorXd lower, upper, effort;
  dJointID base_weld = nullptr;
  double total_mass = 0.0, urdf_mass = 0.0;

  // State and command.
  Eigen::VectorXd q, qd, tau;
  JointCommand command;
  std::vector<int> feet;  // link indices
  std::vector<int> tracked;  // links with acceleration tracking
  std::vector<Eigen::Vector3d> tracked_velocity, tracked_accel;

  ~Impl() override {
    if (!w) return;
    detail::ensureOdeThread();
    auto it = std::find(w->hooks.begin(), w->hooks.end(), this);
    if (it != w->hooks.end()) w->hooks.erase(it);
    for (BodyInfo& b : bodies) {
      if (b.sensor) b.sensor->body = nullptr;
      for (dGeomID g : b.geoms) dGeomDestroy(g);
    }
    for (JointInfo& j : joints) {
      if (j.id) dJointDestroy(j.id);
    }
    if (base_weld) dJointDestroy(base_weld);
    for (BodyInfo& b : bodies) {
      if (b.id) dBodyDestroy(b.id);
    }
  }

  // World pose of the body link frame of body b.
  Eigen::Isometry3d bodyLinkPose(int b) const {
    const BodyInfo& bi = bodies[static_cast<std::size_t>(b)];
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = quatFromOde(dBodyGetQuaternion(bi.id)).normalized().toRotationMatrix();
    t.translation() = toEigen(dBodyGetPosition(bi.id)) - t.linear() * bi.com;
    return t;
  }

  Eigen::Isometry3d linkPose(int l) const {
    const LinkInfo& li = links[static_cast<std::size_t>(l)];
    return bodyLinkPose(li.body) * li.in_body;
  }

  Eigen::Vector3d pointVelocity(int b, const Eigen::Vector3d& p) const {
    dVector3 v;
    dBodyGetPointVel(bodies[static_cast<std::size_t>(b)].id, p.x(), p.y(), p.z(), v);
    return toEigen(v);
  }

  // Reads q, qd (unwrapping hinge angles around the previous q).
  void readJoints() {
    for (std::size_t j = 0; j < joints.size(); ++j) {
      JointInfo& ji = joints[j];
      const Eigen::Index k = static_cast<Eigen::Index>(j);
      if (ji.type == JointType::Prismatic) {
        q[k] = dJointGetSliderPosition(ji.id);
        qd[k] = dJointGetSliderPositionRate(ji.id);
      } else {
        const double a = dJointGetHingeAngle(ji.id);
        ji.ode_angle = a;
        q[k] = q[k] + wrapToPi(a - q[k]);
        qd[k] = dJointGetHingeAngleRate(ji.id);
      }
    }
  }

  // Sets ODE's stops of hinge k from its limits in the unwrapped q, shifted by the whole
  // turns between q and ODE's wrapped angle a. A shifted low stop at or below -pi cannot be
  // reached from a without a wrap and is off (likewise a high stop at or above pi); a stop
  // beyond a on the far side of the wrap (the joint overshot it) stays on and pushes back.
  // With both off the high stop goes to pi instead of +inf: ODE tests its stops only while
  // one of them lies within [-pi, pi], and otherwise keeps the stop state of the last test.
  void setHingeStops(const JointInfo& ji, Eigen::Index k) const {
    const double shift = 2.0 * M_PI * ji.stop_turns;
    const double lo = lower[k] - shift, hi = upper[k] - shift;
    const bool lo_on = lo > -M_PI, hi_on = hi < M_PI;
    dJointSetHingeParam(ji.id, dParamLoStop, lo_on ? lo : -dInfinity);
    dJointSetHingeParam(ji.id, dParamHiStop, hi_on ? hi : (lo_on ? dInfinity : M_PI));
  }

  // True within kStopMargin of (or beyond) a finite position limit of joint k.
  bool nearStop(Eigen::Index k) const {
    return q[k] < lower[k] + kStopMargin || q[k] > upper[k] - kStopMargin;
  }

  void beforeStep() override {
    const double h = w->config.time_step;
    const double warm_fraction = w->config.warm_start;
    const bool warm = warm_fraction > 0.0;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      JointInfo& ji = joints[j];
      const Eigen::Index k = static_cast<Eigen::Index>(j);
      const bool hinge = ji.type != JointType::Prismatic;
      const double limit = effort[k];
      const double kp = std::max(0.0, command.kp[k]), kd = std::max(0.0, command.kd[k]);
      double motor_vel = 0.0, motor_fmax = 0.0, motor_cfm = w->config.joint_cfm;
      double explicit_tau = -ji.damping * qd[k];
      if (config.actuation == ActuatorMode::Servo) {
        const double ff = std::clamp(command.tau[k], -limit, limit);
        explicit_tau += ff;
        // A motor only for gains with a normal h kp + kd (a subnormal one would make the
        // motor's CFM 1 / (h kp + kd) infinite).
        if (std::isnormal(h * kp + kd)) {
          const double s = h * kp + kd;
          motor_vel = command.qd[k] + kp / s * (command.q[k] - q[k]);
          motor_cfm = 1.0 / s;
          motor_fmax = std::isfinite(limit) ? std::max(0.0, limit - std::abs(ff)) : dInfinity;
          // At a stop ODE applies the motor's bound as a plain torque: an unlimited servo
          // gets the explicit PD torque as its bound there instead of an infinite one.
          if (!std::isfinite(motor_fmax) && nearStop(k)) {
            motor_fmax = std::abs(kp * (command.q[k] - q[k]) + kd * (command.qd[k] - qd[k]));
          }
        }
        tau[k] = ff;  // the motor part is added after the step
      } else {
        const double t = command.tau[k] + kp * (command.q[k] - q[k]) + kd * (command.qd[k] - qd[k]);
        const double sat = std::clamp(t, -limit, limit);
        explicit_tau += sat;
        tau[k] = sat;
        motor_fmax = ji.friction;  // Coulomb friction: a motor holding zero velocity
      }
      // Geometry of the step's constraint rows, for reading the motor torque afterwards.
      dVector3 ax;
      if (hinge) {
        dVector3 anchor;
        dJointGetHingeAxis(ji.id, ax);
        dJointGetHingeAnchor(ji.id, anchor);
        ji.lever = toEigen(dBodyGetPosition(bodies[static_cast<std::size_t>(ji.body)].id)) -
                   toEigen(anchor);
      } else {
        dJointGetSliderAxis(ji.id, ax);
      }
      ji.axis_w = toEigen(ax);
      if (hinge && warm) {
        // Warm start: the hinge's constraint wrench of the last step, applied as external
        // forces in the current geometry (force at each body's anchor, torque perpendicular
        // to the current axis), so the solver only computes the change. For the equality rows
        // this shifts the unknowns without changing the problem. The motor torque along the
        // axis is shifted too, with the motor's bound reduced by it so that the total stays
        // within the effort limit; not near a stop (ODE shares the stop and motor row).
        dVector3 anchor1, anchor2;
        dJointGetHingeAnchor(ji.id, anchor1);
        dJointGetHingeAnchor2(ji.id, anchor2);
        const Eigen::Vector3d& a = ji.axis_w;
        ji.applied_force = warm_fraction * ji.warm_force;
        ji.applied_torque = warm_fraction * (ji.warm_torque - a * a.dot(ji.warm_torque));
        const bool near_stop = nearStop(k);
        ji.applied_motor = 0.0;
        if (motor_fmax > 0.0 && !near_stop) {
          // At most half the bound, so that the solver keeps a range of at least half the
          // bound on both sides of zero (a saturated motor can still let go).
          const double cap = 0.5 * motor_fmax;
          ji.applied_motor = std::clamp(warm_fraction * ji.warm_motor, -cap, cap);
          if (std::isfinite(motor_fmax)) motor_fmax -= std::abs(ji.applied_motor);
          // The motor row is soft (qd_new = target - CFM tau): the solver's part delta of
          // tau = applied + delta satisfies it with the target lowered by CFM * applied.
          motor_vel -= motor_cfm * ji.applied_motor;
        }
        const Eigen::Vector3d& f = ji.applied_force;
        const Eigen::Vector3d t = ji.applied_torque + ji.applied_motor * a;
        dBodyID child = bodies[static_cast<std::size_t>(ji.body)].id;
        dBodyID parent = bodies[static_cast<std::size_t>(bodies[static_cast<std::size_t>(ji.body)].parent)].id;
        dBodyAddForceAtPos(child, f.x(), f.y(), f.z(), anchor1[0], anchor1[1], anchor1[2]);
        dBodyAddTorque(child, t.x(), t.y(), t.z());
        dBodyAddForceAtPos(parent, -f.x(), -f.y(), -f.z(), anchor2[0], anchor2[1], anchor2[2]);
        dBodyAddTorque(parent, -t.x(), -t.y(), -t.z());
      }
      if (hinge) {
        if (ji.has_stops) {
          const double turns = std::round((q[k] - ji.ode_angle) / (2.0 * M_PI));
          if (turns != ji.stop_turns) {
            ji.stop_turns = turns;
            setHingeStops(ji, k);
          }
        }
        dJointSetHingeParam(ji.id, dParamVel, motor_vel);
        dJointSetHingeParam(ji.id, dParamFMax, motor_fmax);
        dJointSetHingeParam(ji.id, dParamCFM, motor_cfm);
        dJointAddHingeTorque(ji.id, explicit_tau);
      } else {
        dJointSetSliderParam(ji.id, dParamVel, motor_vel);
        dJointSetSliderParam(ji.id, dParamFMax, motor_fmax);
        dJointSetSliderParam(ji.id, dParamCFM, motor_cfm);
        dJointAddSliderForce(ji.id, explicit_tau);
      }
    }
    for (std::size_t t = 0; t < tracked.size(); ++t) {
      tracked_velocity[t] = linkOriginVelocity(tracked[t]);
    }
  }

  Eigen::Vector3d linkOriginVelocity(int l) const {
    return pointVelocity(links[static_cast<std::size_t>(l)].body, linkPose(l).translation());
  }

  void afterStep() override {
    readJoints();
    const bool warm = w->config.warm_start > 0.0;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      JointInfo& ji = joints[j];
      const Eigen::Index k = static_cast<Eigen::Index>(j);
      // The joint's constraint wrench on the child body: the solver's part (feedback) plus
      // the warm start applied before the step; torque about the anchor.
      Eigen::Vector3d f = toEigen(ji.feedback.f1);
      if (ji.type == JointType::Prismatic) {
        if (config.actuation == ActuatorMode::Servo) tau[k] += f.dot(ji.axis_w);
        continue;
      }
      Eigen::Vector3d t = toEigen(ji.feedback.t1) + ji.lever.cross(f);
      if (warm) {
        f += ji.applied_force;
        t += ji.applied_torque + ji.applied_motor * ji.axis_w;
        const double along = t.dot(ji.axis_w);
        ji.warm_force = f;
        ji.warm_torque = t - along * ji.axis_w;
        ji.warm_motor = along;
      }
      // Motor (and stop) torque about the joint axis.
      if (config.actuation == ActuatorMode::Servo) tau[k] += t.dot(ji.axis_w);
    }
    const double h = w->config.time_step;
    for (std::size_t t = 0; t < tracked.size(); ++t) {
      tracked_accel[t] = (linkOriginVelocity(tracked[t]) - tracked_velocity[t]) / h;
    }
  }

  void build(const std::string& xml, const std::string& source);
  void placeBodies(const Eigen::Isometry3d& base, const Eigen::VectorXd& qv,
                   const Eigen::Vector3d& v_base, const Eigen::Vector3d& w_base,
                   const Eigen::VectorXd& qdv);
};

void Robot::Impl::build(const std::string& xml, const std::string& source) {
  const detail::UrdfScan scan = detail::scanUrdf(xml, source);
  const urdf::ModelInterfaceSharedPtr& model = scan.model;
  name = model->getName();
  urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) throw Error(source + ": the URDF has no root link");

  // Joint indices in document order.
  for (const std::string& jn : scan.joint_order) {
    joint_index[jn] = static_cast<int>(joint_names.size());
    joint_names.push_back(jn);
  }
  joints.resize(joint_names.size());

  // Bodies: depth-first from the root, merging fixed children.
  bodies.push_back(BodyInfo{});
  bodies[0].link = root->name;
  struct Item {
    urdf::LinkConstSharedPtr link;
    int body;
    Eigen::Isometry3d in_body;
  };
  std::vector<Item> todo{{root, 0, Eigen::Isometry3d::Identity()}};
  while (!todo.empty()) {
    Item it = todo.back();
    todo.pop_back();
    const int li = static_cast<int>(links.size());
    links.push_back(LinkInfo{it.link->name, it.body, it.in_body});
    link_index[it.link->name] = li;
    link_names.push_back(it.link->name);
    BodyInfo& b = bodies[static_cast<std::size_t>(it.body)];
    if (it.link->inertial && it.link->inertial->mass > 0.0) {
      const urdf::Inertial& in = *it.link->inertial;
      // Model error: mass and rotational inertia scaled by the same factor s (the link's
      // density scaled), so the link's CoM and radii of gyration are unchanged.
      const auto scale = config.mass_scale.find(it.link->name);
      const double s = scale == config.mass_scale.end() ? 1.0 : scale->second;
      const double mass = s * in.mass;
      const Eigen::Isometry3d t = it.in_body * toIsometry(in.origin);
      Eigen::Matrix3d i_local;
      i_local << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      i_local *= s;
      const Eigen::Vector3d c = t.translation();
      // Inertia about the body link origin: R I R^T + m (|c|^2 E - c c^T).
      b.inertia += t.linear() * i_local * t.linear().transpose() +
                   mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
      b.first_moment += mass * c;
      b.mass += mass;
      b.urdf_mass += in.mass;
    }
    for (std::size_t ci = 0; ci < it.link->collision_array.size(); ++ci) {
      const urdf::CollisionSharedPtr& col = it.link->collision_array[ci];
      if (!col || !col->geometry) continue;
      ShapeSpec s;
      s.pose = it.in_body * toIsometry(col->origin);
      const urdf::Geometry& g = *col->geometry;
      if (g.type == urdf::Geometry::BOX) {
        const auto& box = static_cast<const urdf::Box&>(g);
        s.kind = ShapeSpec::Box;
        s.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      } else if (g.type == urdf::Geometry::SPHERE) {
        s.kind = ShapeSpec::Sphere;
        s.size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(g).radius, 0, 0);
      } else if (g.type == urdf::Geometry::CYLINDER) {
        const auto& cyl = static_cast<const urdf::Cylinder&>(g);
        const bool capsule = scan.capsules.count({it.link->name, static_cast<int>(ci)}) > 0;
        s.kind = capsule ? ShapeSpec::Capsule : ShapeSpec::Cylinder;
        s.size = Eigen::Vector3d(cyl.radius, cyl.length, 0);
      } else {
        continue;  // meshes: no collision shape
      }
      // Dimensions ODE takes (box edges; sphere radius; cylinder and capsule radius, length),
      // all > 0 but a capsule's cylindrical length, which may be 0 (a sphere).
      const int used = s.kind == ShapeSpec::Box ? 3 : s.kind == ShapeSpec::Sphere ? 1 : 2;
      const int positive = s.kind == ShapeSpec::Capsule ? 1 : used;
      const bool sizes_ok = s.size.head(used).allFinite() && s.size.head(used).minCoeff() >= 0.0 &&
                            s.size.head(positive).minCoeff() > 0.0;
      if (!sizes_ok) {
        throw Error(source + ": link '" + it.link->name +
                    "': collision shape with a size that is not a finite number > 0");
      }
      b.shapes.push_back(s);
    }
    for (const urdf::JointSharedPtr& j : it.link->child_joints) {
      urdf::LinkConstSharedPtr child = model->getLink(j->child_link_name);
      const Eigen::Isometry3d origin = it.in_body * toIsometry(j->parent_to_joint_origin_transform);
      if (j->type == urdf::Joint::FIXED) {
        todo.push_back({child, it.body, origin});
        continue;
      }
      if (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::CONTINUOUS &&
          j->type != urdf::Joint::PRISMATIC) {
        throw Error(source + ": joint '" + j->name +
                    "': unsupported type (walk::sim supports revolute, continuous, prismatic "
                    "and fixed joints)");
      }
      auto found = joint_index.find(j->name);
      if (found == joint_index.end()) {
        throw Error(source + ": joint '" + j->name + "' not found in the document scan");
      }
      const int nb = static_cast<int>(bodies.size());
      bodies.push_back(BodyInfo{});
      bodies.back().link = child->name;
      bodies.back().parent = it.body;
      bodies.back().joint = found->second;
      JointInfo& ji = joints[static_cast<std::size_t>(found->second)];
      ji.name = j->name;
      ji.type = j->type == urdf::Joint::REVOLUTE     ? JointType::Revolute
                : j->type == urdf::Joint::CONTINUOUS ? JointType::Continuous
                                                     : JointType::Prismatic;
      ji.body = nb;
      ji.origin = origin;
      ji.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      if (ji.axis.norm() < 1e-12) throw Error(source + ": joint '" + j->name + "': zero axis");
      ji.axis.normalize();
      if (j->dynamics) {
        ji.damping = j->dynamics->damping;
        ji.friction = j->dynamics->friction;
      }
      todo.push_back({child, nb, Eigen::Isometry3d::Identity()});
    }
  }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].body < 0) {
      throw Error(source + ": joint '" + joint_names[j] + "' is not part of the link tree");
    }
  }

  // Limits.
  const Eigen::Index n = static_cast<Eigen::Index>(joints.size());
  lower = Eigen::VectorXd::Constant(n, -kInf);
  upper = Eigen::VectorXd::Constant(n, kInf);
  effort = Eigen::VectorXd::Constant(n, kInf);
  for (Eigen::Index k = 0; k < n; ++k) {
    urdf::JointConstSharedPtr j = model->getJoint(joint_names[static_cast<std::size_t>(k)]);
    if (j->limits) {
      if (j->type != urdf::Joint::CONTINUOUS) {
        if (j->limits->lower > j->limits->upper) {
          throw Error(source + ": joint '" + j->name + "': limit lower " +
                      std::to_string(j->limits->lower) + " is above upper " +
                      std::to_string(j->limits->upper));
        }
        if (j->limits->lower < j->limits->upper) {  // lower = upper: no limits given
          lower[k] = j->limits->lower;
          upper[k] = j->limits->upper;
        }
      }
      if (j->limits->effort > 0) effort[k] = j->limits->effort;
    }
  }

  // Mass properties about each body's CoM.
  for (BodyInfo& b : bodies) {
    if (b.mass <= 0.0) {
      // A massless moving link: ODE needs a positive mass; give it 1 g at the link origin.
      b.mass = 1e-3;
      b.urdf_mass = 1e-3;
      b.inertia = 1e-7 * Eigen::Matrix3d::Identity();
      b.first_moment.setZero();
    }
    b.com = b.first_moment / b.mass;
    b.inertia -= b.mass * (b.com.squaredNorm() * Eigen::Matrix3d::Identity() -
                           b.com * b.com.transpose());
    b.inertia = 0.5 * (b.inertia + b.inertia.transpose()).eval();
    total_mass += b.mass;
    urdf_mass += b.urdf_mass;
    b.link_index = link_index.at(b.link);
  }

  // ODE mass of each body, checked before any ODE body exists.
  std::vector<dMass> ode_mass(bodies.size());
  for (std::size_t bi = 0; bi < bodies.size(); ++bi) {
    const BodyInfo& b = bodies[bi];
    dMass& m = ode_mass[bi];
    dMassSetZero(&m);
    const Eigen::Matrix3d& I = b.inertia;
    dMassSetParameters(&m, b.mass, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2),
                       I(1, 2));
    if (!dMassCheck(&m)) {
      // Round-off on a nearly singular inertia: lift the diagonal slightly.
      const double eps = 1e-9 + 1e-6 * std::abs(I.trace());
      dMassSetParameters(&m, b.mass, 0, 0, 0, I(0, 0) + eps, I(1, 1) + eps, I(2, 2) + eps,
                         I(0, 1), I(0, 2), I(1, 2));
    }
    if (!I.allFinite() || !dMassCheck(&m)) {
      throw Error(source + ": link '" + b.link +
                  "' (with the links fixed to it): inertia about the centre of mass is not "
                  "positive definite");
    }
  }

  // ODE bodies and geoms.
  for (std::size_t bi = 0; bi < bodies.size(); ++bi) {
    BodyInfo& b = bodies[bi];
    b.id = dBodyCreate(w->world);
    dBodySetMass(b.id, &ode_mass[bi]);
    dBodySetGyroscopicMode(b.id, 1);
    for (const ShapeSpec& s : b.shapes) {
      dGeomID g = nullptr;
      switch (s.kind) {
        case ShapeSpec::Box: g = dCreateBox(w->dynamic_space, s.size.x(), s.size.y(), s.size.z()); break;
        case ShapeSpec::Sphere: g = dCreateSphere(w->dynamic_space, s.size.x()); break;
        case ShapeSpec::Cylinder: g = dCreateCylinder(w->dynamic_space, s.size.x(), s.size.y()); break;
        case ShapeSpec::Capsule: g = dCreateCapsule(w->dynamic_space, s.size.x(), s.size.y()); break;
      }
      dGeomSetBody(g, b.id);
      // ODE body frame = body link frame moved to the CoM.
      const Eigen::Vector3d p = s.pose.translation() - b.com;
      dGeomSetOffsetPosition(g, p.x(), p.y(), p.z());
      dQuaternion dq;
      quatToOde(Eigen::Quaterniond(s.pose.linear()), dq);
      dGeomSetOffsetQuaternion(g, dq);
      dGeomSetCategoryBits(g, kRobotCategory);
      dGeomSetCollideBits(g, kTerrainCategory | kFreeCategory);
      b.geoms.push_back(g);
    }
  }

  // Joints, created with the robot at q = 0 (their zero) at the configured base pose.
  placeBodies(config.base_pose, Eigen::VectorXd::Zero(n), Eigen::Vector3d::Zero(),
              Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(n));
  for (std::size_t j = 0; j < joints.size(); ++j) {
    JointInfo& ji = joints[j];
    const BodyInfo& child = bodies[static_cast<std::size_t>(ji.body)];
    const BodyInfo& parent = bodies[static_cast<std::size_t>(child.parent)];
    const Eigen::Isometry3d frame = bodyLinkPose(ji.body);
    const Eigen::Vector3d axis = frame.linear() * ji.axis;
    const Eigen::Vector3d anchor = frame.translation();
    const Eigen::Index k = static_cast<Eigen::Index>(j);
    if (ji.type == JointType::Prismatic) {
      ji.id = dJointCreateSlider(w->world, nullptr);
      dJointAttach(ji.id, child.id, parent.id);
      dJointSetSliderAxis(ji.id, axis.x(), axis.y(), axis.z());
      if (std::isfinite(lower[k])) {
        dJointSetSliderParam(ji.id, dParamLoStop, lower[k]);
        dJointSetSliderParam(ji.id, dParamHiStop, upper[k]);
      }
    } else {
      ji.id = dJointCreateHinge(w->world, nullptr);
      dJointAttach(ji.id, child.id, parent.id);
      dJointSetHingeAnchor(ji.id, anchor.x(), anchor.y(), anchor.z());
      dJointSetHingeAxis(ji.id, axis.x(), axis.y(), axis.z());
      ji.has_stops = std::isfinite(lower[k]) || std::isfinite(upper[k]);
      if (ji.has_stops) setHingeStops(ji, k);  // at q = 0: no turns
    }
    dJointSetFeedback(ji.id, &ji.feedback);
  }
  if (config.base == BaseType::Fixed) {
    base_weld = dJointCreateFixed(w->world, nullptr);
    dJointAttach(base_weld, bodies[0].id, nullptr);
    dJointSetFixed(base_weld);
  }
}

void Robot::Impl::placeBodies(const Eigen::Isometry3d& base, const Eigen::VectorXd& qv,
                              const Eigen::Vector3d& v_base, const Eigen::Vector3d& w_base,
                              const Eigen::VectorXd& qdv) {
  // Forward kinematics of the body link frames with velocities (bodies are in topological
  // order: parents first).
  const std::size_t nb = bodies.size();
  std::vector<Eigen::Isometry3d> pose(nb);
  std::vector<Eigen::Vector3d> vel(nb), omega(nb);  // origin velocity, angular velocity
  for (std::size_t b = 0; b < nb; ++b) {
    const BodyInfo& bi = bodies[b];
    if (bi.parent < 0) {
      pose[b] = base;
      vel[b] = v_base;
      omega[b] = w_base;
    } else {
      const JointInfo& ji = joints[static_cast<std::size_t>(bi.joint)];
      const std::size_t p = static_cast<std::size_t>(bi.parent);
      const double qj = qv[bi.joint], qdj = qdv[bi.joint];
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (ji.type == JointType::Prismatic) {
        motion.translation() = ji.axis * qj;
      } else {
        motion.linear() = Eigen::AngleAxisd(qj, ji.axis).toRotationMatrix();
      }
      const Eigen::Isometry3d joint_frame = pose[p] * ji.origin;
      pose[b] = joint_frame * motion;
      const Eigen::Vector3d axis_w = joint_frame.linear() * ji.axis;
      const Eigen::Vector3d o = pose[b].translation();
      vel[b] = vel[p] + omega[p].cross(o - pose[p].translation());
      omega[b] = omega[p];
      if (ji.type == JointType::Prismatic) {
        vel[b] += axis_w * qdj;
      } else {
        omega[b] += axis_w * qdj;
        // The joint axis passes through the joint frame origin, which is o (motion is a
        // pure rotation about it), so it adds no origin velocity.
      }
    }
    const Eigen::Vector3d c = pose[b] * bi.com;
    dBodySetPosition(bi.id, c.x(), c.y(), c.z());
    dQuaternion dq;
    quatToOde(Eigen::Quaterniond(pose[b].linear()).normalized(), dq);
    dBodySetQuaternion(bi.id, dq);
    const Eigen::Vector3d vc = vel[b] + omega[b].cross(c - pose[b].translation());
    dBodySetLinearVel(bi.id, vc.x(), vc.y(), vc.z());
    dBodySetAngularVel(bi.id, omega[b].x(), omega[b].y(), omega[b].z());
    dBodySetForce(bi.id, 0, 0, 0);
    dBodySetTorque(bi.id, 0, 0, 0);
  }
}

void validate(const RobotConfig& c) {
  for (Eigen::Index i = 0; i < c.q.size(); ++i) {
    require(std::abs(c.q[i]) <= kMaxJointPosition, "robot.joints[" + std::to_string(i) + "]",
            "a joint position within +-1e3 rad (or m)", c.q[i]);
  }
  for (Eigen::Index i = 0; i < c.qd.size(); ++i) {
    require(std::abs(c.qd[i]) <= kMaxJointVelocity,
            "robot.joint_velocities[" + std::to_string(i) + "]",
            "a joint velocity within +-1e4 rad/s (or m/s)", c.qd[i]);
  }
  const Eigen::Vector3d p = c.base_pose.translation();
  for (int i = 0; i < 3; ++i) {
    require(std::abs(p[i]) <= kMaxBasePosition, "robot.base_position[" + std::to_string(i) + "]",
            "a coordinate within +-1e4 m", p[i]);
  }
  // A rotation: finite, R'R = I, det R = +1 (rotationFromRpy of finite angles gives one).
  const Eigen::Matrix3d R = c.base_pose.linear();
  const double orthogonality = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  require(R.allFinite() && orthogonality <= 1e-6 && R.determinant() > 0, "robot.base_rpy",
          "finite angles (a rotation, |R'R - I| <= 1e-6)", orthogonality);
  const Eigen::Vector3d& v = c.base_linear_velocity;
  require(v.allFinite() && v.norm() <= kMaxBaseLinearVelocity, "robot.base_linear_velocity",
          "a norm of at most 1e3 m/s", v.norm());
  for (const auto& [link, factor] : c.mass_scale) {
    require(factor > 0 && factor <= kMaxMassScale, "robot.mass_scale." + link,
            "a factor in (0, 100]", factor);
  }
  const Eigen::Vector3d& w = c.base_angular_velocity;
  require(w.allFinite() && w.norm() <= kMaxBaseAngularVelocity, "robot.base_angular_velocity",
          "a norm of at most 1e4 rad/s", w.norm());
}

// ---- Robot ------------------------------------------------------------------------------

Robot::Robot(World& world, const RobotConfig& config) : impl_(std::make_unique<Impl>()) {
  validate(config);
  detail::ensureOdeThread();
  Impl& m = *impl_;
  m.world = &world;
  m.w = &world.impl();
  m.config = config;
  std::string xml = config.urdf_xml;
  const std::string source = config.urdf.empty() ? std::string("<urdf text>") : config.urdf;
  if (xml.empty()) {
    std::ifstream in(config.urdf);
    if (!in) throw Error("robot.urdf: cannot open URDF file '" + config.urdf + "'");
    std::ostringstream s;
    s << in.rdbuf();
    xml = s.str();
  }
  m.build(xml, source);
  for (const auto& [link, factor] : config.mass_scale) {
    if (m.link_index.count(link) == 0) {
      throw Error("robot.mass_scale." + link + ": no link named '" + link + "' in " + source);
    }
  }
  const Eigen::Index n = static_cast<Eigen::Index>(m.joints.size());
  m.q = Eigen::VectorXd::Zero(n);
  m.qd = Eigen::VectorXd::Zero(n);
  m.tau = Eigen::VectorXd::Zero(n);
  for (const std::string& f : config.feet) {
    if (m.link_index.count(f) == 0) {
      throw Error("robot.feet: no link named '" + f + "' in " + source);
    }
    const int l = linkIndex(f);
    m.feet.push_back(l);
    m.bodies[static_cast<std::size_t>(m.links[static_cast<std::size_t>(l)].body)].foot = true;
  }
  // A contact sensor on every body: foot wrenches and the terrain contacts of the others.
  for (auto& b : m.bodies) b.sensor = m.w->addSensor(b.id);
  m.w->hooks.push_back(&m);
  setState(config.base_pose, config.q, config.base_linear_velocity, config.base_angular_velocity,
           config.qd);
}

Robot::~Robot() = default;

const RobotConfig& Robot::config() const { return impl_->config; }
const World& Robot::world() const { return *impl_->world; }
int Robot::footLink(int foot) const { return impl_->feet[static_cast<std::size_t>(foot)]; }
const std::string& Robot::name() const { return impl_->name; }
int Robot::nq() const { return static_cast<int>(impl_->joints.size()); }
const std::vector<std::string>& Robot::jointNames() const { return impl_->joint_names; }
const Eigen::VectorXd& Robot::effortLimits() const { return impl_->effort; }
const Eigen::VectorXd& Robot::lowerLimits() const { return impl_->lower; }
const Eigen::VectorXd& Robot::upperLimits() const { return impl_->upper; }
const std::vector<std::string>& Robot::linkNames() const { return impl_->link_names; }
const std::string& Robot::baseLink() const { return impl_->bodies[0].link; }
int Robot::bodyCount() const { return static_cast<int>(impl_->bodies.size()); }

int Robot::jointIndex(const std::string& name) const {
  auto it = impl_->joint_index.find(name);
  if (it == impl_->joint_index.end()) {
    throw Error("robot '" + impl_->name + "': no joint named '" + name + "'");
  }
  return it->second;
}

int Robot::linkIndex(const std::string& name) const {
  auto it = impl_->link_index.find(name);
  if (it == impl_->link_index.end()) {
    throw Error("robot '" + impl_->name + "' (" + impl_->config.urdf + "): no link named '" +
                name + "'");
  }
  return it->second;
}

void Robot::setState(const Eigen::Isometry3d& base, const Eigen::VectorXd& q,
                     const Eigen::Vector3d& base_linear, const Eigen::Vector3d& base_angular,
                     const Eigen::VectorXd& qd) {
  Impl& m = *impl_;
  const Eigen::Index n = nq();
  if (q.size() != 0 && q.size() != n) {
    throw Error("robot '" + m.name + "': initial joint vector has " + std::to_string(q.size()) +
                " entries, expected " + std::to_string(n));
  }
  if (qd.size() != 0 && qd.size() != n) {
    throw Error("robot '" + m.name + "': initial joint velocity vector has " +
                std::to_string(qd.size()) + " entries, expected " + std::to_string(n));
  }
  detail::ensureOdeThread();
  const Eigen::VectorXd qv = q.size() ? q : Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd qdv = qd.size() ? qd : Eigen::VectorXd::Zero(n);
  const bool fixed = m.config.base == BaseType::Fixed;
  m.placeBodies(base, qv, fixed ? Eigen::Vector3d::Zero() : base_linear,
                fixed ? Eigen::Vector3d::Zero() : base_angular, qdv);
  if (m.base_weld) dJointSetFixed(m.base_weld);
  m.q = qv;
  m.qd = qdv;
  m.tau.setZero();
  for (auto& ji : m.joints) {
    ji.warm_force.setZero();
    ji.warm_torque.setZero();
    ji.warm_motor = 0.0;
  }
  m.readJoints();  // ODE's own reading, unwrapped around the requested q
  m.command = JointCommand::zero(m.q);
  for (std::size_t t = 0; t < m.tracked.size(); ++t) {
    m.tracked_velocity[t] = m.linkOriginVelocity(m.tracked[t]);
    m.tracked_accel[t].setZero();
  }
}

bool Robot::setCommand(const JointCommand& c) {
  const Eigen::Index n = nq();
  if (c.tau.size() != n || c.q.size() != n || c.qd.size() != n || c.kp.size() != n ||
      c.kd.size() != n) {
    return false;
  }
  Impl& m = *impl_;
  m.command.tau = c.tau;
  m.command.q = c.q;
  m.command.qd = c.qd;
  m.command.kp = c.kp;
  m.command.kd = c.kd;
  return true;
}

const JointCommand& Robot::command() const { return impl_->command; }
const Eigen::VectorXd& Robot::jointPositions() const { return impl_->q; }
const Eigen::VectorXd& Robot::jointVelocities() const { return impl_->qd; }
const Eigen::VectorXd& Robot::jointTorques() const { return impl_->tau; }

Eigen::Isometry3d Robot::linkPose(int link) const { return impl_->linkPose(link); }

Twist Robot::linkTwist(int link) const {
  const Impl& m = *impl_;
  Twist t;
  t.linear = m.linkOriginVelocity(link);
  t.angular = toEigen(
      dBodyGetAngularVel(m.bodies[static_cast<std::size_t>(m.links[static_cast<std::size_t>(link)].body)].id));
  return t;
}

Eigen::Isometry3d Robot::basePose() const { return impl_->bodyLinkPose(0); }
Twist Robot::baseTwist() const { return linkTwist(0); }

void Robot::trackAcceleration(int link) {
  Impl& m = *impl_;
  if (std::find(m.tracked.begin(), m.tracked.end(), link) != m.tracked.end()) return;
  m.tracked.push_back(link);
  m.tracked_velocity.push_back(m.linkOriginVelocity(link));
  m.tracked_accel.push_back(Eigen::Vector3d::Zero());
}

Eigen::Vector3d Robot::linkAcceleration(int link) const {
  const Impl& m = *impl_;
  for (std::size_t t = 0; t < m.tracked.size(); ++t) {
    if (m.tracked[t] == link) return m.tracked_accel[t];
  }
  return Eigen::Vector3d::Zero();
}

double Robot::totalMass() const { return impl_->total_mass; }
double Robot::urdfMass() const { return impl_->urdf_mass; }

int Robot::nonFootTerrainContact() const {
  for (const auto& b : impl_->bodies) {
    if (!b.foot && b.sensor && b.sensor->last.terrain_contacts > 0) return b.link_index;
  }
  return -1;
}

Eigen::Vector3d Robot::centerOfMass() const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& b : impl_->bodies) c += b.mass * toEigen(dBodyGetPosition(b.id));
  return c / impl_->total_mass;
}

Eigen::Vector3d Robot::linearMomentum() const {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (const auto& b : impl_->bodies) p += b.mass * toEigen(dBodyGetLinearVel(b.id));
  return p;
}

Eigen::Vector3d Robot::centerOfMassVelocity() const { return linearMomentum() / totalMass(); }

const std::vector<std::string>& Robot::feet() const { return impl_->config.feet; }

FootWrench Robot::footWrench(int foot) const {
  const Impl& m = *impl_;
  const int l = m.feet[static_cast<std::size_t>(foot)];
  const auto& b = m.bodies[static_cast<std::size_t>(m.links[static_cast<std::size_t>(l)].body)];
  const ContactWrench& cw = b.sensor->last;
  const Eigen::Isometry3d sole = m.linkPose(l);
  const Eigen::Vector3d c = toEigen(dBodyGetPosition(b.id));
  const Eigen::Vector3d torque_sole = cw.torque + (c - sole.translation()).cross(cw.force);
  FootWrench fw;
  fw.force = sole.linear().transpose() * cw.force;
  fw.torque = sole.linear().transpose() * torque_sole;
  fw.contacts = cw.contacts;
  return fw;
}

Eigen::Vector3d Robot::totalFootForce() const {
  // Feet sharing one body count once.
  const Impl& m = *impl_;
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  std::vector<int> seen;
  for (int l : m.feet) {
    const int b = m.links[static_cast<std::size_t>(l)].body;
    if (std::find(seen.begin(), seen.end(), b) != seen.end()) continue;
    seen.push_back(b);
    f += m.bodies[static_cast<std::size_t>(b)].sensor->last.force;
  }
  return f;
}

void Robot::addForce(int link, const Eigen::Vector3d& force, const Eigen::Vector3d& point) {
  const Impl& m = *impl_;
  const Eigen::Vector3d p = m.linkPose(link) * point;
  dBodyAddForceAtPos(
      m.bodies[static_cast<std::size_t>(m.links[static_cast<std::size_t>(link)].body)].id,
      force.x(), force.y(), force.z(), p.x(), p.y(), p.z());
}

bool Robot::stateIsSane(double max_position, double max_velocity, double max_angular_velocity,
                        std::string* what) const {
  for (const auto& b : impl_->bodies) {
    const Eigen::Vector3d p = toEigen(dBodyGetPosition(b.id));
    const Eigen::Vector3d v = toEigen(dBodyGetLinearVel(b.id));
    const Eigen::Vector3d w = toEigen(dBodyGetAngularVel(b.id));
    const dReal* q = dBodyGetQuaternion(b.id);
    const bool finite = p.allFinite() && v.allFinite() && w.allFinite() && std::isfinite(q[0]) &&
                        std::isfinite(q[1]) && std::isfinite(q[2]) && std::isfinite(q[3]);
    const char* bad = !finite                         ? "non-finite state"
                      : p.norm() > max_position        ? "position beyond the limit"
                      : v.norm() > max_velocity        ? "speed beyond the limit"
                      : w.norm() > max_angular_velocity ? "angular speed beyond the limit"
                                                       : nullptr;
    if (bad) {
      if (what) {
        std::ostringstream s;
        s << "link '" << b.link << "': " << bad << " (|p| = " << p.norm()
          << " m, |v| = " << v.norm() << " m/s, |omega| = " << w.norm() << " rad/s)";
        *what = s.str();
      }
      return false;
    }
  }
  return true;
}

}  // namespace walk::sim
