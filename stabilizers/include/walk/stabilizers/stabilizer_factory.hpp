#pragma once
/// \file
/// Builds a stabilizer by its registered name from a YAML config (the scenario's choice).
///
/// YAML form for makeStabilizer(node): a map with `type` (a registered name) and the keys of
/// that stabilizer's config, e.g.
///   { type: zmp_admittance, com_height: 0.8, gravity: 9.81, control_period: 0.001,
///     k_x: 8.0, k_p: 1.5, max_com_offset: 0.1 }
/// Loading is strict (walk::loadConfig): missing or unknown keys are walk::Errors naming them.

#include <memory>
#include <string>
#include <vector>

#include "walk/stabilizers/stabilizer.hpp"

namespace walk {

class ConfigNode;

/// The registered names, in registration order ("zmp_admittance", "dcm_feedback", "hip_strategy",
/// "passivity").
const std::vector<std::string>& stabilizerNames();

/// Builds the stabilizer `name` from `config` (the map of its config keys, loaded strictly).
/// Throws walk::Error for an unknown name (listing the known ones) or a bad config.
std::unique_ptr<Stabilizer> makeStabilizer(const std::string& name, const ConfigNode& config);

/// Builds the stabilizer named by the `type` key of `node` from the other keys of `node`.
std::unique_ptr<Stabilizer> makeStabilizer(const ConfigNode& node);

}  // namespace walk
