#include "walk/stabilizers/stabilizer.hpp"

#include <cmath>
#include <span>

namespace walk {

const char* describe(StabilizerFailure failure) {
  switch (failure) {
    case StabilizerFailure::None: return "none";
    case StabilizerFailure::NonFiniteReference: return "non-finite reference";
    case StabilizerFailure::NonFiniteEstimate: return "non-finite state estimate";
    case StabilizerFailure::NonFiniteWrench: return "non-finite foot wrench";
    case StabilizerFailure::NoContact: return "no foot in contact (no measured ZMP)";
    case StabilizerFailure::MissingSupportPolygon: return "missing or empty support polygon";
    case StabilizerFailure::BadFootCount: return "foot count out of range";
    case StabilizerFailure::ForceDistributionFailed: return "contact-force distribution failed";
  }
  return "unknown";
}

StabilizerFailure checkStabilizerInput(const StabilizerInput& input) {
  const StabilizerReference& r = input.reference;
  if (!r.com_position.allFinite() || !r.com_velocity.allFinite() || !r.zmp.allFinite() ||
      !r.dcm.allFinite() || !r.base_orientation.coeffs().allFinite() ||
      !r.base_angular_velocity.allFinite()) {
    return StabilizerFailure::NonFiniteReference;
  }
  const StabilizerEstimate& e = input.estimate;
  if (!e.com_position.allFinite() || !e.com_velocity.allFinite() ||
      !e.base_orientation.coeffs().allFinite() || !e.base_angular_velocity.allFinite()) {
    return StabilizerFailure::NonFiniteEstimate;
  }
  if (input.foot_count < 0 || input.foot_count > kStabilizerMaxFeet) {
    return StabilizerFailure::BadFootCount;
  }
  for (int i = 0; i < input.foot_count; ++i) {
    const StabilizerFoot& f = input.feet[static_cast<std::size_t>(i)];
    if (!f.in_contact) continue;
    if (!f.wrench.point.allFinite() || !f.wrench.force.allFinite() ||
        !f.wrench.torque.allFinite()) {
      return StabilizerFailure::NonFiniteWrench;
    }
  }
  if (!std::isfinite(input.ground_height)) return StabilizerFailure::NonFiniteReference;
  return StabilizerFailure::None;
}

bool measuredZmp(const StabilizerInput& input, Eigen::Vector2d& zmp) {
  std::array<ContactWrench, kStabilizerMaxFeet> contact{};
  std::size_t n = 0;
  const int count = input.foot_count < kStabilizerMaxFeet ? input.foot_count : kStabilizerMaxFeet;
  for (int i = 0; i < count; ++i) {
    const StabilizerFoot& f = input.feet[static_cast<std::size_t>(i)];
    if (f.in_contact) contact[n++] = f.wrench;
  }
  if (n == 0) return false;
  const auto p = combinedZmp(std::span<const ContactWrench>(contact.data(), n), input.ground_height);
  if (!p) return false;
  zmp = p->head<2>();
  return true;
}

void holdStabilizerOutput(const StabilizerOutput* last, const StabilizerInput& input,
                          StabilizerFailure failure, StabilizerOutput& output) {
  output.status = StabilizerStatus::Failed;
  output.failure = failure;
  output.com_velocity.setZero();
  output.has_foot_wrenches = false;
  output.zmp_clamped = false;
  for (ContactWrench& w : output.foot_wrenches) w = ContactWrench{};
  const StabilizerReference& r = input.reference;
  const StabilizerEstimate& e = input.estimate;
  if (last != nullptr) {
    output.com_position = last->com_position;
    output.zmp = last->zmp;
  } else if (r.com_position.allFinite() && r.zmp.allFinite()) {
    output.com_position = r.com_position;
    output.zmp = r.zmp;
  } else if (e.com_position.allFinite()) {
    output.com_position = e.com_position;
    output.zmp = e.com_position.head<2>();
  } else {
    output.com_position.setZero();
    output.zmp.setZero();
  }
  output.measured_zmp = output.zmp;
  output.unclamped_zmp = output.zmp;
  output.cmp = output.zmp;
  if (last != nullptr && last->has_trunk_tilt) {
    output.trunk_tilt = last->trunk_tilt;
    output.has_trunk_tilt = true;
  } else {
    output.trunk_tilt.setZero();
    output.has_trunk_tilt = false;
  }
}

}  // namespace walk
