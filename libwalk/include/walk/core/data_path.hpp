#pragma once
/// \file
/// Locating the data shipped with walk (robots, plans, scenarios).

#include <string>

namespace walk {

/// Absolute path of a shipped data file given relative to the source tree, for example
/// dataPath("models/robots/biped.urdf").
///
/// Looks in $WALK_DATA_DIR, then in the source tree walk was built from, then in the installed
/// share folder (<prefix>/share/walk). Throws walk::Error naming every place it looked.
std::string dataPath(const std::string& relative);

}  // namespace walk
