#include "walk/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <random>

#include "ode_context.hpp"
#include "walk/core/error.hpp"
#include "world_impl.hpp"

namespace walk::sim {

std::string stepMethodName(StepMethod method) {
  return method == StepMethod::Dantzig ? "dantzig" : "quickstep";
}

StepMethod stepMethodFromName(const std::string& name) {
  if (name == "dantzig") return StepMethod::Dantzig;
  if (name == "quickstep") return StepMethod::QuickStep;
  throw Error("world.method: expected one of dantzig, quickstep; got '" + name + "'");
}

namespace {

// walk::require for a key of the world section.
void require(bool ok, const char* field, const char* expected, double got) {
  if (!ok) walk::require(false, std::string("world.") + field, expected, got);
}

// ODE's random generator is process-wide; QuickStep above 8 sweeps reorders rows with it.
std::mutex& odeRandomMutex() {
  static std::mutex m;
  return m;
}

// Uniform double in [0, 1) from the top 53 bits (the same on every platform).
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

void validate(const WorldConfig& c) {
  for (int i = 0; i < 3; ++i) {
    if (!(std::abs(c.gravity[i]) <= kMaxGravity)) {
      walk::require(false, "world.gravity[" + std::to_string(i) + "]",
                    "a component within +-1e3 m/s^2", c.gravity[i]);
    }
  }
  require(c.time_step >= kMinTimeStep && c.time_step <= kMaxTimeStep, "time_step",
          "a number in [1e-6, 1] s", c.time_step);
  require(c.iterations >= 1 && c.iterations <= kMaxIterations, "iterations",
          "an integer in [1, 100000]", c.iterations);
  require(c.sor > 0 && c.sor < 2, "sor", "a number in (0, 2)", c.sor);
  require(c.exact_interval >= 0, "exact_interval", "an integer >= 0", c.exact_interval);
  require(c.warm_start >= 0 && c.warm_start <= 1, "warm_start", "a number in [0, 1]",
          c.warm_start);
  require(c.joint_erp >= 0 && c.joint_erp <= 1, "joint_erp", "a number in [0, 1]", c.joint_erp);
  require(c.joint_cfm >= 0 && c.joint_cfm <= 1, "joint_cfm", "a number in [0, 1]", c.joint_cfm);
  require(c.contact.stiffness > 0 && c.contact.stiffness <= kMaxContactStiffness,
          "contact.stiffness", "a number in (0, 1e12] N/m", c.contact.stiffness);
  require(c.contact.damping >= 0 && c.contact.damping <= kMaxContactDamping, "contact.damping",
          "a number in [0, 1e9] N s/m", c.contact.damping);
  require(std::isfinite(c.contact.cfm(c.time_step)), "contact.stiffness",
          "stiffness and damping with a finite contact CFM 1 / (time_step stiffness + damping)",
          c.contact.stiffness);
  require(c.contact.friction >= 0 && c.contact.friction <= kMaxFriction, "contact.friction",
          "a number in [0, 1e3]", c.contact.friction);
  require(c.contact.max_contacts >= 1 && c.contact.max_contacts <= 64, "contact.max_contacts",
          "an integer in [1, 64]", c.contact.max_contacts);
  validate(c.terrain);
}

// ---- Impl -------------------------------------------------------------------------------

BodySensor* World::Impl::addSensor(dBodyID body) {
  sensors.push_back(BodySensor{body, {}});
  BodySensor* s = &sensors.back();
  dBodySetData(body, s);
  return s;
}

FeedbackRecord* World::Impl::nextFeedback() {
  const std::size_t chunk = feedback_used / kChunk;
  if (chunk == feedback_chunks.size()) {
    feedback_chunks.push_back(std::make_unique<std::array<FeedbackRecord, kChunk>>());
  }
  FeedbackRecord* r = &(*feedback_chunks[chunk])[feedback_used % kChunk];
  ++feedback_used;
  return r;
}

void World::Impl::nearCallback(void* data, dGeomID g1, dGeomID g2) {
  auto* self = static_cast<World::Impl*>(data);
  if (dGeomIsSpace(g1) || dGeomIsSpace(g2)) {
    dSpaceCollide2(g1, g2, data, &World::Impl::nearCallback);
    return;
  }
  self->collide(g1, g2);
}

void World::Impl::collide(dGeomID g1, dGeomID g2) {
  // Category filter: robots do not collide with themselves, terrain not with terrain.
  if (!(dGeomGetCategoryBits(g1) & dGeomGetCollideBits(g2)) &&
      !(dGeomGetCategoryBits(g2) & dGeomGetCollideBits(g1))) {
    return;
  }
  dBodyID b1 = dGeomGetBody(g1);
  dBodyID b2 = dGeomGetBody(g2);
  if (b1 == b2) return;  // same body or both static
  if (b1 && b2 && dAreConnectedExcluding(b1, b2, dJointTypeContact)) return;

  const int n = dCollide(g1, g2, config.contact.max_contacts, &contact_buffer[0].geom,
                         sizeof(dContact));
  // Terrain on one side (static or moving ground): the other side's body counts the contact,
  // and robot geometry records the contact point.
  const unsigned long cat1 = dGeomGetCategoryBits(g1), cat2 = dGeomGetCategoryBits(g2);
  const bool terrain1 = (cat1 & kTerrainCategory) != 0, terrain2 = (cat2 & kTerrainCategory) != 0;
  const bool with_terrain = terrain1 != terrain2;
  const bool robot_on_terrain =
      with_terrain && ((terrain1 ? cat2 : cat1) & kRobotCategory) != 0;
  for (int i = 0; i < n; ++i) {
    dContact& c = contact_buffer[static_cast<std::size_t>(i)];
    c.surface = surface;
    dJointID j = dJointCreateContact(world, contact_group, &c);
    dJointAttach(j, b1, b2);
    auto* s1 = b1 ? static_cast<BodySensor*>(dBodyGetData(b1)) : nullptr;
    auto* s2 = b2 ? static_cast<BodySensor*>(dBodyGetData(b2)) : nullptr;
    if (with_terrain) {
      if (BodySensor* s = terrain1 ? s2 : s1) ++s->terrain_now;
      if (robot_on_terrain && robot_terrain_points.size() < robot_terrain_points.capacity()) {
        robot_terrain_points.push_back(toEigen(c.geom.pos));
      }
    }
    if (s1 || s2) {
      FeedbackRecord* r = nextFeedback();
      r->sensor1 = s1;
      r->sensor2 = s2;
      dJointSetFeedback(j, &r->feedback);
    }
  }
}

// ---- World ------------------------------------------------------------------------------

World::World(const WorldConfig& config) : impl_(std::make_unique<Impl>()) {
  validate(config);
  detail::ensureOdeThread();
  Impl& m = *impl_;
  m.config = config;
  const double h = config.time_step;

  m.world = dWorldCreate();
  // ODE's default step threading is shared by every world; give each world its own.
  m.threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(
      m.world, dThreadingImplementationGetFunctions(m.threading), m.threading);
  dWorldSetGravity(m.world, config.gravity.x(), config.gravity.y(), config.gravity.z());
  dWorldSetERP(m.world, config.joint_erp);
  dWorldSetCFM(m.world, config.joint_cfm);
  dWorldSetQuickStepNumIterations(m.world, config.iterations);
  dWorldSetQuickStepW(m.world, config.sor);
  dWorldSetContactSurfaceLayer(m.world, 0.0);
  dWorldSetContactMaxCorrectingVel(m.world, dInfinity);
  dWorldSetAutoDisableFlag(m.world, 0);
  // Step memory: ODE grows its arena (a malloc inside dWorldStep) whenever a step has more
  // constraint rows than any before, e.g. when a falling robot's knees and pelvis add contacts.
  // A reserve of 4 MiB (the exact solver's m x m LCP matrix for m = 700 rows) and twice the
  // need on growth keeps such steps allocation-free.
  dWorldStepReserveInfo reserve{};
  reserve.struct_size = sizeof(reserve);
  reserve.reserve_factor = 2.0f;
  reserve.reserve_minimum = 4U << 20;
  dWorldSetStepMemoryReservationPolicy(m.world, &reserve);
  m.dynamic_space = dSimpleSpaceCreate(nullptr);
  m.terrain_space = dHashSpaceCreate(nullptr);
  m.contact_group = dJointGroupCreate(0);

  m.surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
  m.surface.mu = config.contact.friction;
  m.surface.soft_erp = config.contact.erp(h);
  m.surface.soft_cfm = config.contact.cfm(h);
  m.contact_buffer.resize(static_cast<std::size_t>(config.contact.max_contacts));
  m.robot_terrain_points.reserve(static_cast<std::size_t>(kMaxRecordedContacts));

  // Terrain geometry.
  const TerrainConfig& t = config.terrain;
  auto addStatic = [&](dGeomID g) {
    dGeomSetCategoryBits(g, kTerrainCategory);
    dGeomSetCollideBits(g, kRobotCategory | kFreeCategory);
    m.terrain_geoms.push_back(g);
  };
  auto addBox = [&](double cx, double cy, double zlo, double zhi, double sx, double sy) {
    dGeomID g = dCreateBox(m.terrain_space, sx, sy, zhi - zlo);
    dGeomSetPosition(g, cx, cy, 0.5 * (zlo + zhi));
    addStatic(g);
  };
  if (t.type == TerrainType::Slope) {
    const double a = t.slope_angle, d = t.slope_direction;
    const Eigen::Vector3d n(-std::sin(a) * std::cos(d), -std::sin(a) * std::sin(d), std::cos(a));
    addStatic(dCreatePlane(m.terrain_space, n.x(), n.y(), n.z(), n.z() * t.height));
  } else if (t.type == TerrainType::Platforms) {
    // The floor: the bottom of the deepest platform.
    double depth = 0.0;
    for (const PlatformConfig& p : t.platforms) depth = std::max(depth, p.size.z());
    m.floor_height = t.height - depth;
    addStatic(dCreatePlane(m.terrain_space, 0, 0, 1, m.floor_height));
  } else if (t.type == TerrainType::Ramp) {
    // The floor at the lower of the two flat heights (terrain.hpp).
    addStatic(dCreatePlane(m.terrain_space, 0, 0, 1, std::min(t.height, rampTopHeight(t))));
  } else if (t.type != TerrainType::Tilting) {
    addStatic(dCreatePlane(m.terrain_space, 0, 0, 1, t.height));
  }
  m.buildMovingTerrain();
  if (t.type == TerrainType::Stairs) {
    for (int i = 0; i < t.stair_count; ++i) {
      const double x0 = t.stair_start + i * t.stair_run;
      const double len = (i + 1 == t.stair_count) ? t.stair_landing : t.stair_run;
      addBox(x0 + 0.5 * len, 0.0, t.height - 0.05, t.height + (i + 1) * t.stair_rise, len,
             t.stair_width);
    }
  }
  if (t.type == TerrainType::Ramp && t.ramp_angle != 0.0) {
    const double a = t.ramp_angle, x0 = t.ramp_start, x1 = t.ramp_start + t.ramp_length;
    const double z0 = t.height, z1 = rampTopHeight(t), floor = std::min(z0, z1);
    // The raised flat part, from the floor (less 5 cm) up to the higher flat height; its face
    // toward the incline lies at the incline's high end, where the incline's top face ends.
    if (a > 0) {
      addBox(x1 + 0.5 * t.ramp_landing, 0.0, floor - 0.05, z1, t.ramp_landing, t.ramp_width);
    } else {
      addBox(x0 - 0.5 * t.ramp_landing, 0.0, floor - 0.05, z0, t.ramp_landing, t.ramp_width);
    }
    // The incline: a box of the slope's length turned about y by -a (so +x rises by a), its
    // top face from (x0, z0) to (x1, z1). Its end faces run down the top face's normal
    // n = (-sin a, 0, cos a): at the low end under the floor plane, at the high end under the
    // raised flat part, so no edge stands above the surface.
    const double run = t.ramp_length / std::cos(a);
    dGeomID g = dCreateBox(m.terrain_space, run, t.ramp_width, kRampThickness);
    const Eigen::Vector3d n(-std::sin(a), 0.0, std::cos(a));
    const Eigen::Vector3d c =
        Eigen::Vector3d(0.5 * (x0 + x1), 0.0, 0.5 * (z0 + z1)) - 0.5 * kRampThickness * n;
    dGeomSetPosition(g, c.x(), c.y(), c.z());
    dMatrix3 R;
    dRFromAxisAndAngle(R, 0, 1, 0, -a);
    dGeomSetRotation(g, R);
    addStatic(g);
  }
  if (t.type == TerrainType::Rough) {
    m.rough_cells = static_cast<int>(std::ceil(t.rough_extent / t.rough_cell - 1e-9));
    std::mt19937_64 rng(t.rough_seed);
    m.rough_tops.resize(static_cast<std::size_t>(m.rough_cells) * m.rough_cells);
    const double x0 = -0.5 * m.rough_cells * t.rough_cell;
    for (int i = 0; i < m.rough_cells; ++i) {
      for (int j = 0; j < m.rough_cells; ++j) {
        double top = t.height + t.rough_amplitude * uniform01(rng);
        const double cx = t.rough_offset.x() + x0 + (i + 0.5) * t.rough_cell;
        const double cy = t.rough_offset.y() + x0 + (j + 0.5) * t.rough_cell;
        // Overlap with the open square: a cell that only touches its border keeps its height
        // (the tolerance absorbs the rounding of the cell centres).
        const double reach = t.rough_flat_start + 0.5 * t.rough_cell - 1e-9 * t.rough_cell;
        if (t.rough_flat_start > 0.0 && std::abs(cx) < reach && std::abs(cy) < reach) {
          top = t.height + 0.5 * t.rough_amplitude;  // the flat start
        }
        m.rough_tops[static_cast<std::size_t>(i) * m.rough_cells + j] = top;
        addBox(cx, cy, t.height - 0.05, top, t.rough_cell, t.rough_cell);
      }
    }
  }
}

World::~World() {
  if (!impl_) return;
  detail::ensureOdeThread();
  Impl& m = *impl_;
  dJointGroupDestroy(m.contact_group);
  dSpaceDestroy(m.dynamic_space);  // destroys the geoms it holds (cleanup mode on)
  dSpaceDestroy(m.terrain_space);
  dWorldSetStepThreadingImplementation(m.world, nullptr, nullptr);
  dWorldDestroy(m.world);  // destroys bodies and joints
  dThreadingFreeImplementation(m.threading);
}

const WorldConfig& World::config() const { return impl_->config; }
double World::timeStep() const { return impl_->config.time_step; }
double World::time() const { return static_cast<double>(impl_->steps) * impl_->config.time_step; }
std::int64_t World::stepCount() const { return impl_->steps; }
std::int64_t World::solverMessages() const { return impl_->messages; }
std::span<const Eigen::Vector3d> World::robotTerrainContacts() const {
  return impl_->robot_terrain_points;
}

void World::step() {
  Impl& m = *impl_;
  detail::ensureOdeThread();
  const std::int64_t messages_before = detail::odeMessageCount();

  for (StepHook* hook : m.hooks) hook->beforeStep();

  // Contacts for this step.
  m.feedback_used = 0;
  m.robot_terrain_points.clear();
  // Pairs inside the dynamic space: only free bodies collide there (robot geometry has no
  // robot bit in its collide bits), so without free bodies the pass finds nothing.
  if (!m.free_bodies.empty()) dSpaceCollide(m.dynamic_space, &m, &Impl::nearCallback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(m.dynamic_space),
                 reinterpret_cast<dGeomID>(m.terrain_space), &m, &Impl::nearCallback);

  // Integrate.
  const double h = m.config.time_step;
  const bool exact_now = m.config.exact_interval > 0 && m.steps % m.config.exact_interval == 0;
  if (m.config.method == StepMethod::Dantzig || exact_now) {
    dWorldStep(m.world, h);
  } else if (m.config.iterations <= 8) {
    dWorldQuickStep(m.world, h);
  } else {
    std::lock_guard<std::mutex> lock(odeRandomMutex());
    dRandSetSeed(m.ode_seed);
    dWorldQuickStep(m.world, h);
    m.ode_seed = dRandGetSeed();
  }

  // Contact wrenches of this step.
  for (BodySensor& s : m.sensors) {
    s.last = ContactWrench{};
    s.last.terrain_contacts = s.terrain_now;
    s.terrain_now = 0;
  }
  for (std::size_t k = 0; k < m.feedback_used; ++k) {
    const FeedbackRecord& r = (*m.feedback_chunks[k / Impl::kChunk])[k % Impl::kChunk];
    if (r.sensor1) {
      r.sensor1->last.force += toEigen(r.feedback.f1);
      r.sensor1->last.torque += toEigen(r.feedback.t1);
      ++r.sensor1->last.contacts;
    }
    if (r.sensor2) {
      r.sensor2->last.force += toEigen(r.feedback.f2);
      r.sensor2->last.torque += toEigen(r.feedback.t2);
      ++r.sensor2->last.contacts;
    }
  }
  dJointGroupEmpty(m.contact_group);
  ++m.steps;
  // The moving ground at its exact pose of the new time (and the velocity of the next step).
  if (!m.terrain_bodies.empty()) m.moveTerrain(m.steps);
  for (StepHook* hook : m.hooks) hook->afterStep();
  m.messages += detail::odeMessageCount() - messages_before;
}

double World::terrainHeight(double x, double y) const {
  const Impl& m = *impl_;
  const TerrainConfig& t = m.config.terrain;
  switch (t.type) {
    case TerrainType::Plane: return t.height;
    case TerrainType::Slope:
      return t.height + std::tan(t.slope_angle) *
                            (x * std::cos(t.slope_direction) + y * std::sin(t.slope_direction));
    case TerrainType::Stairs: {
      if (std::abs(y) > 0.5 * t.stair_width || x < t.stair_start) return t.height;
      const double end = t.stair_start + (t.stair_count - 1) * t.stair_run + t.stair_landing;
      if (x > end) return t.height;
      const int i = std::min(static_cast<int>(std::floor((x - t.stair_start) / t.stair_run)),
                             t.stair_count - 1);
      return t.height + (i + 1) * t.stair_rise;
    }
    case TerrainType::Ramp: {
      const double x0 = t.ramp_start, x1 = t.ramp_start + t.ramp_length;
      const double z1 = rampTopHeight(t), floor = std::min(t.height, z1);
      if (t.ramp_angle == 0.0 || std::abs(y) > 0.5 * t.ramp_width) return floor;
      if (t.ramp_angle > 0) {  // flat start on the floor, incline, top landing, floor again
        if (x < x0) return t.height;
        if (x <= x1) return t.height + (x - x0) * std::tan(t.ramp_angle);
        return x <= x1 + t.ramp_landing ? z1 : floor;
      }
      // Floor, start platform, incline, floor at the bottom.
      if (x < x0) return x >= x0 - t.ramp_landing ? t.height : floor;
      if (x <= x1) return t.height + (x - x0) * std::tan(t.ramp_angle);
      return z1;
    }
    case TerrainType::Rough: {
      const double x0 = -0.5 * m.rough_cells * t.rough_cell;
      const int i = static_cast<int>(std::floor((x - t.rough_offset.x() - x0) / t.rough_cell));
      const int j = static_cast<int>(std::floor((y - t.rough_offset.y() - x0) / t.rough_cell));
      if (i < 0 || j < 0 || i >= m.rough_cells || j >= m.rough_cells) return t.height;
      return m.rough_tops[static_cast<std::size_t>(i) * m.rough_cells + j];
    }
    case TerrainType::Platforms:
    case TerrainType::Tilting: return m.movingTerrainHeight(x, y, time());
  }
  return t.height;
}

// ---- free bodies ------------------------------------------------------------------------

namespace {
void requireFreeBody(const World::Impl& m, int id) {
  if (id < 0 || id >= static_cast<int>(m.free_bodies.size())) {
    throw Error("World: no free body with id " + std::to_string(id));
  }
}
// Attaches geometry g to the free body b (it collides with terrain, robots and other free
// bodies), gives b a contact sensor and returns its id.
int addFreeBody(World::Impl& m, dBodyID b, dGeomID g) {
  dGeomSetBody(g, b);
  dGeomSetCategoryBits(g, kFreeCategory);
  dGeomSetCollideBits(g, kTerrainCategory | kRobotCategory | kFreeCategory);
  m.free_bodies.push_back(b);
  m.free_sensors.push_back(m.addSensor(b));
  return static_cast<int>(m.free_bodies.size()) - 1;
}
}  // namespace

int World::addBox(double mass, const Eigen::Vector3d& size, const Eigen::Isometry3d& pose) {
  if (!(mass > 0) || !(size.minCoeff() > 0)) {
    throw Error("World::addBox: expected mass > 0 and edge lengths > 0");
  }
  detail::ensureOdeThread();
  Impl& m = *impl_;
  dBodyID b = dBodyCreate(m.world);
  dMass dm;
  dMassSetBoxTotal(&dm, mass, size.x(), size.y(), size.z());
  dBodySetMass(b, &dm);
  dBodySetPosition(b, pose.translation().x(), pose.translation().y(), pose.translation().z());
  dQuaternion q;
  quatToOde(Eigen::Quaterniond(pose.rotation()), q);
  dBodySetQuaternion(b, q);
  dGeomID g = dCreateBox(m.dynamic_space, size.x(), size.y(), size.z());
  return addFreeBody(m, b, g);
}

int World::addSphere(double mass, double radius, const Eigen::Vector3d& position) {
  if (!(mass > 0) || !(radius > 0)) {
    throw Error("World::addSphere: expected mass > 0 and radius > 0");
  }
  detail::ensureOdeThread();
  Impl& m = *impl_;
  dBodyID b = dBodyCreate(m.world);
  dMass dm;
  dMassSetSphereTotal(&dm, mass, radius);
  dBodySetMass(b, &dm);
  dBodySetPosition(b, position.x(), position.y(), position.z());
  dGeomID g = dCreateSphere(m.dynamic_space, radius);
  return addFreeBody(m, b, g);
}

BodyState World::bodyState(int id) const {
  requireFreeBody(*impl_, id);
  dBodyID b = impl_->free_bodies[static_cast<std::size_t>(id)];
  BodyState s;
  s.position = toEigen(dBodyGetPosition(b));
  s.orientation = quatFromOde(dBodyGetQuaternion(b));
  s.linear_velocity = toEigen(dBodyGetLinearVel(b));
  s.angular_velocity = toEigen(dBodyGetAngularVel(b));
  return s;
}

void World::setBodyVelocity(int id, const Eigen::Vector3d& linear,
                            const Eigen::Vector3d& angular) {
  requireFreeBody(*impl_, id);
  dBodyID b = impl_->free_bodies[static_cast<std::size_t>(id)];
  dBodySetLinearVel(b, linear.x(), linear.y(), linear.z());
  dBodySetAngularVel(b, angular.x(), angular.y(), angular.z());
}

const ContactWrench& World::bodyContactWrench(int id) const {
  requireFreeBody(*impl_, id);
  return impl_->free_sensors[static_cast<std::size_t>(id)]->last;
}

void World::addBodyForce(int id, const Eigen::Vector3d& force, const Eigen::Vector3d& point) {
  requireFreeBody(*impl_, id);
  dBodyAddForceAtPos(impl_->free_bodies[static_cast<std::size_t>(id)], force.x(), force.y(),
                     force.z(), point.x(), point.y(), point.z());
}

}  // namespace walk::sim
