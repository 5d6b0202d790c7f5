#pragma once
// Private to walk::core: a check of a YAML text before yaml-cpp reads it.

#include <optional>
#include <string>

namespace walk::detail {

/// A place in a text, 0-based.
struct TextPosition {
  int line = 0;
  int column = 0;
};

/// The first ',' that begins a token outside every flow collection ("[...]", "{...}"), if
/// any: a ',' at the start of a document, after a complete node ("[1],", "\"x\",", "&a,")
/// or at the start of a line that ends a block list ("- a\n,"). Such a comma is never valid
/// YAML, and yaml-cpp 0.7's YAML::LoadAll, instead of failing, loops forever on it when it
/// comes where a document's node would begin: it makes an empty document without consuming
/// the comma, again and again, allocating as it goes. Commas that belong to a scalar (quoted,
/// block, or plain with its continuation lines) or a comment, or that separate the entries
/// of a flow collection, are not reported.
std::optional<TextPosition> findStrayComma(const std::string& text);

/// The first NUL character, if any. YAML text holds none; yaml-cpp takes a text with a NUL
/// in its first bytes for UTF-16 or UTF-32 ("\0," is a UTF-16 comma, on which it loops as
/// on a stray comma), which findStrayComma(), reading UTF-8, cannot see.
std::optional<TextPosition> findNul(const std::string& text);

}  // namespace walk::detail
