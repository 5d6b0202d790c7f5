#include "walk/stabilizers/stabilizer_factory.hpp"

#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"
#include "walk/stabilizers/dcm_feedback.hpp"
#include "walk/stabilizers/hip_strategy.hpp"
#include "walk/stabilizers/passivity.hpp"
#include "walk/stabilizers/zmp_admittance.hpp"

namespace walk {
namespace {

template <class Config, class Type>
std::unique_ptr<Stabilizer> build(const ConfigNode& node) {
  Config config;
  loadConfig(node, config);
  return std::make_unique<Type>(config);
}

std::string knownNames() {
  std::string list;
  for (const std::string& n : stabilizerNames()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

}  // namespace

const std::vector<std::string>& stabilizerNames() {
  static const std::vector<std::string> names{"zmp_admittance", "dcm_feedback", "hip_strategy",
                                              "passivity"};
  return names;
}

std::unique_ptr<Stabilizer> makeStabilizer(const std::string& name, const ConfigNode& config) {
  if (name == "zmp_admittance") return build<ZmpAdmittanceConfig, ZmpAdmittance>(config);
  if (name == "dcm_feedback") return build<DcmFeedbackConfig, DcmFeedback>(config);
  if (name == "hip_strategy") return build<HipStrategyConfig, HipStrategy>(config);
  if (name == "passivity") return build<PassivityConfig, Passivity>(config);
  throw Error("unknown stabilizer '" + name + "'; known stabilizers: " + knownNames());
}

std::unique_ptr<Stabilizer> makeStabilizer(const ConfigNode& node) {
  const std::string name = node.choice("type", stabilizerNames());
  return makeStabilizer(name, node);
}

}  // namespace walk
