#pragma once
// Private to walk::sim: what urdfdom does not keep from a URDF text.

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace walk::sim::detail {

/// Result of scanUrdf().
struct UrdfScan {
  /// Names of the non-fixed <joint> elements of <robot>, in document order.
  std::vector<std::string> joint_order;
  /// (link name, index of the <collision> within the link) of every <capsule> geometry.
  std::set<std::pair<std::string, int>> capsules;
  /// The text with every <capsule> element renamed <cylinder>, for urdfdom.
  std::string text;
};

/// Scans the XML tags of a URDF (comments, processing instructions and CDATA skipped).
/// Throws walk::Error (naming `source`) on an unterminated tag or comment.
UrdfScan scanUrdf(const std::string& xml, const std::string& source);

}  // namespace walk::sim::detail
