#pragma once
// Test support: a config struct loaded strictly from YAML text (its load() through
// walk::loadConfig, which rejects unknown keys), named `source` in error messages.
//   const ZmpTrackingConfig c = walk::test::loadConfigText<ZmpTrackingConfig>("k_x: 9\n", "z.yaml");

#include <string>

#include "walk/core/config/config_file.hpp"
#include "walk/core/config/config_node.hpp"

namespace walk::test {

template <class Config>
Config loadConfigText(const std::string& yaml, const std::string& source) {
  const ConfigFile file = ConfigFile::parse(yaml, source);
  Config config;
  loadConfig(file.root(), config);
  return config;
}

}  // namespace walk::test
