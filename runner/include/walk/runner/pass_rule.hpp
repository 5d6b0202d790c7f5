#pragma once
/// \file
/// Pass rules of a comparison: conditions on the fields of a result, all of which must hold.
///
/// \code{.yaml}
///   pass: {survived: true}                                 # equality: true / false / a string
///   pass: {survived: true, max_base_tilt: {max: 0.2}}      # a number in [min, max] (either end)
///   pass: {impulse: {min: 20}}                             # a search experiment's fields
/// \endcode
///
/// A run experiment's fields are those of the run's JSON summary (walk/sim/run_summary.hpp),
/// addressed by key path (`disturbances[0].settle_time`); a search experiment's are `value`
/// (the largest value that survived), `impulse` and `bound` (comparison_table.hpp). A field that
/// the result does not have fails the rule and is named in the verdict.

#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "walk/core/config/config_node.hpp"

namespace walk::runner {

/// A field of a result: missing (std::monostate), a boolean, a number or a string.
using FieldValue = std::variant<std::monostate, bool, double, std::string>;

/// Looks a field up by key path; std::monostate when the result has no such field.
using FieldLookup = std::function<FieldValue(const std::string& key_path)>;

/// The field as text: "true", "0.0123", "completed", "missing".
std::string fieldText(const FieldValue& value);

/// One condition on one field: equal to `equals`, or a number within [min, max].
struct PassCondition {
  std::string field;                ///< key path of the field
  FieldValue equals;                ///< std::monostate for a range condition
  std::optional<double> min, max;   ///< bounds of a range condition (at least one)
  /// "survived = true", "max_base_tilt <= 0.2", "0.1 <= impulse <= 3".
  std::string describe() const;
};

/// The outcome of a rule on one result.
struct PassVerdict {
  bool pass = true;
  /// Why it failed: "survived is false (expected true)", "torque_rms missing from the result".
  std::string reason;
};

/// Conditions that must all hold; an empty rule passes everything and shows no mark.
struct PassRule {
  std::vector<PassCondition> conditions;
  bool empty() const { return conditions.empty(); }
  PassVerdict evaluate(const FieldLookup& lookup) const;
  /// The conditions joined by ", " ("survived = true, max_base_tilt <= 0.2").
  std::string describe() const;
};

/// Reads a rule from a map of field -> true | false | a number | a string | {min, max}.
void load(const ConfigNode& node, PassRule& rule);

}  // namespace walk::runner
