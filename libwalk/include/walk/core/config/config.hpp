#pragma once
/// \file
/// Strict YAML configuration of walk: everything a component needs in one include.
///
/// - walk::ConfigFile: load/parse a document, apply "key.path=value" command-line overrides.
/// - walk::ConfigNode: typed, strict reads (required/optional/choice), finish() rejects
///   unknown keys with their full key path, file and line.
/// - walk::NumberCheck: finiteness and bounds of the numbers read.
/// - walk::ConfigWriter: YAML output with full-precision doubles (--dump-plan, --dump-scenario).
/// - walk::loadConfig(node, cfg) / walk::loadConfigFile(path, cfg, overrides).

#include "walk/core/config/config_file.hpp"
#include "walk/core/config/config_node.hpp"
#include "walk/core/config/config_writer.hpp"
#include "walk/core/config/number_check.hpp"
