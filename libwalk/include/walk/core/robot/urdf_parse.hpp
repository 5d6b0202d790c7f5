#pragma once
/// \file
/// Strict URDF parsing with urdfdom: errors carry the source name and urdfdom's own message.

#include <memory>
#include <string>

namespace urdf {
class ModelInterface;
}

namespace walk {

/// Read a whole text file; throws walk::Error naming the path when it cannot be read.
std::string readTextFile(const std::string& path);

/// Parse URDF text. Throws walk::Error "<source>: invalid URDF: <urdfdom's messages>" when
/// urdfdom rejects it (malformed XML, unknown parent link, missing attributes, ...).
std::shared_ptr<urdf::ModelInterface> parseUrdf(const std::string& xml, const std::string& source);

}  // namespace walk
