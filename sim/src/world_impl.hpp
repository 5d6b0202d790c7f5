#pragma once
// Private to walk::sim: the ODE objects behind a World, shared with Robot.

#include <ode/ode.h>

#include <array>
#include <deque>
#include <memory>
#include <vector>

#include "walk/sim/world.hpp"

namespace walk::sim {

/// Collision categories (ODE category/collide bits).
inline constexpr unsigned long kTerrainCategory = 1UL;
inline constexpr unsigned long kRobotCategory = 2UL;
inline constexpr unsigned long kFreeCategory = 4UL;

/// Contact-force accumulator of one body; the body's user data points to it.
struct BodySensor {
  dBodyID body = nullptr;
  ContactWrench last;  ///< wrench of the last completed step
  int terrain_now = 0;  ///< terrain contact points found for the step being taken
};

/// One contact joint whose force is read back after the step.
struct FeedbackRecord {
  dJointFeedback feedback;
  BodySensor* sensor1 = nullptr;  ///< sensor of the contact's body 1 (or null)
  BodySensor* sensor2 = nullptr;  ///< sensor of the contact's body 2 (or null)
};

/// Something that acts before and reads back after every step (a Robot).
struct StepHook {
  virtual ~StepHook() = default;
  /// Adds this step's forces (called before collision detection). Never throws.
  virtual void beforeStep() = 0;
  /// Reads the new state and the contact wrenches. Never throws.
  virtual void afterStep() = 0;
};

struct World::Impl {
  WorldConfig config;
  dWorldID world = nullptr;
  dThreadingImplementationID threading = nullptr;  ///< this world's own (self-threaded) job queue
  dSpaceID dynamic_space = nullptr;  ///< robot and free-body geometry
  dSpaceID terrain_space = nullptr;  ///< static ground geometry
  dJointGroupID contact_group = nullptr;
  std::vector<dGeomID> terrain_geoms;
  std::vector<double> rough_tops;  ///< rough terrain: top height of each cell, row-major in x
  int rough_cells = 0;             ///< cells per side

  dSurfaceParameters surface{};          ///< contact surface for every contact joint
  std::vector<dContact> contact_buffer;  ///< max_contacts entries, reused by every pair

  // Feedback records in fixed-size chunks: addresses stay valid while the pool grows.
  static constexpr std::size_t kChunk = 256;
  std::vector<std::unique_ptr<std::array<FeedbackRecord, kChunk>>> feedback_chunks;
  std::size_t feedback_used = 0;

  std::deque<BodySensor> sensors;  ///< stable addresses (dBodySetData points here)
  std::vector<dBodyID> free_bodies;
  std::vector<BodySensor*> free_sensors;

  std::vector<StepHook*> hooks;  ///< robots of this world, in creation order

  // Moving ground (terrain.hpp): kinematic bodies, one per platform, or the tilting plate.
  std::vector<dBodyID> terrain_bodies;
  double floor_height = 0.0;  ///< platforms: the floor plane's height [m]
  /// Robot-terrain contact points of the last step (capacity kMaxRecordedContacts, reserved).
  std::vector<Eigen::Vector3d> robot_terrain_points;

  std::int64_t steps = 0;
  std::int64_t messages = 0;
  unsigned long ode_seed = 0;  ///< this world's copy of ODE's random seed (QuickStep > 8 sweeps)

  /// Registers a contact-force accumulator for `body` (sets the body's user data).
  BodySensor* addSensor(dBodyID body);
  /// Next free feedback record (grows the pool by one chunk when needed).
  FeedbackRecord* nextFeedback();
  /// Builds the kinematic bodies of the moving grounds (in moving_terrain.cpp).
  void buildMovingTerrain();
  /// Places the moving ground at its pose of step k (t_k = k h) with the mean velocity of
  /// [t_k, t_{k+1}] (terrain.hpp). Never throws, allocates nothing.
  void moveTerrain(std::int64_t k);
  /// Height of the moving ground under (x, y) at time t [m].
  double movingTerrainHeight(double x, double y, double t) const;
  /// Collision callback for a pair of geoms or spaces.
  static void nearCallback(void* data, dGeomID g1, dGeomID g2);
  void collide(dGeomID g1, dGeomID g2);
};

/// Eigen <-> ODE conversions.
inline Eigen::Vector3d toEigen(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
inline Eigen::Quaterniond quatFromOde(const dReal* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}
inline void quatToOde(const Eigen::Quaterniond& q, dQuaternion out) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

}  // namespace walk::sim
