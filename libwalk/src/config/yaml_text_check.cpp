// A scan of a YAML text before yaml-cpp reads it, for the one construct on which yaml-cpp 0.7
// (Debian 12) loops forever instead of failing: a ',' outside every flow collection where a
// node could begin (see yaml_text_check.hpp).
//
// The scan follows the YAML 1.2 rules that decide whether a ',' begins a token: it is part of
// a comment, a quoted scalar, a block scalar (| or >) or a plain scalar, including the
// continuation lines of a multi-line plain scalar, which in a block context must be indented
// deeper than the enclosing block collection. That needs the columns of the open block
// collections (a list entry "- ", a key "k:" or "? "), which are tracked as YAML defines them:
// a line less indented than a collection closes it, and a list at the column of its parent
// map's keys ("k:\n- a") closes at the first line of that column that is not an entry.
// Where the scan cannot tell (a malformed text), it lets the ',' through: yaml-cpp then
// rejects the text itself, and ConfigFile's document count stops a loop all the same.

#include "yaml_text_check.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace walk::detail {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t'; }

bool isFlowIndicator(char c) { return c == ',' || c == '[' || c == ']' || c == '{' || c == '}'; }

struct Indent {
  int column;
  bool list;  // a block list ("- "), else a block map ("k:" or "? ")
};

class TextScan {
 public:
  explicit TextScan(const std::string& text) : text_(text) {}

  // The position of the first stray comma, if any.
  std::optional<TextPosition> run() {
    std::size_t begin = 0;
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) begin = 3;  // UTF-8 byte order mark
    int line_number = 0;
    while (begin <= text_.size()) {
      std::size_t end = text_.find('\n', begin);
      if (end == std::string::npos) end = text_.size();
      std::size_t stop = end;
      if (stop > begin && text_[stop - 1] == '\r') --stop;
      line_ = std::string_view(text_).substr(begin, stop - begin);
      line_number_ = line_number;
      scanLine();
      if (found_ || end == text_.size()) break;
      begin = end + 1;
      ++line_number;
    }
    return found_;
  }

 private:
  enum class Plain { None, Block, Flow };

  const std::string& text_;
  std::optional<TextPosition> found_;
  std::string_view line_;
  int line_number_ = 0;

  int flow_depth_ = 0;
  std::vector<Indent> indents_;
  char quote_ = 0;              // inside a quoted scalar that goes on over lines
  Plain plain_ = Plain::None;   // a plain scalar that may go on at the next line
  int plain_parent_ = -1;       // its block collection's column (continuation lines: deeper)
  bool block_scalar_ = false;   // inside a block scalar (| or >)
  int block_parent_ = -1;       // its collection's column
  int block_indent_ = -1;       // its content's indentation (-1: not seen yet)
  int key_column_ = -1;         // where the node that may turn out to be a key began
  bool key_allowed_ = true;     // a key may begin here (not after ": " or "--- ")
  bool node_key_allowed_ = true;  // ... where the current node began

  char at(std::size_t i) const { return i < line_.size() ? line_[i] : '\n'; }
  bool blankOrEnd(std::size_t i) const { return i >= line_.size() || isBlank(line_[i]); }
  int topIndent() const { return indents_.empty() ? -1 : indents_.back().column; }


  void scanLine() {
    std::size_t i = 0;
    if (quote_ != 0) {
      i = skipQuoted(0);
      if (quote_ != 0) return;  // the quoted scalar goes on at the next line
    } else {
      std::size_t first = 0;
      while (first < line_.size() && isBlank(line_[first])) ++first;
      const bool empty = first == line_.size();
      if (block_scalar_) {
        if (empty) return;
        const int indent = static_cast<int>(first);
        if (block_indent_ < 0 && indent > block_parent_ && indent >= 1) block_indent_ = indent;
        if (block_indent_ >= 0 && indent >= block_indent_) return;  // content
        block_scalar_ = false;
      }
      if (flow_depth_ == 0 && documentMarker()) {
        indents_.clear();
        plain_ = Plain::None;
        key_column_ = -1;
        key_allowed_ = false;
        i = 3;  // after "---" a node may follow; after "..." only a comment may

      } else if (empty) {
        return;  // an empty line continues a multi-line scalar, if any
      } else if (flow_depth_ == 0 && plain_ == Plain::None && first == 0 && line_[0] == '%') {
        return;  // a directive
      } else if (line_[first] == '#') {
        plain_ = Plain::None;  // a comment line ends a plain scalar
        return;
      } else if ((plain_ == Plain::Block && static_cast<int>(first) > plain_parent_) ||
                 (plain_ == Plain::Flow && !isFlowIndicator(line_[first]) &&
                  !(line_[first] == ':' && blankOrEnd(first + 1)))) {
        i = skipPlain(first);  // a continuation line, commas included in a block context
        key_column_ = -1;
        if (i < line_.size()) plain_ = Plain::None;  // it ends on this line
      } else {
        plain_ = Plain::None;
        if (flow_depth_ == 0) {
          key_column_ = -1;
          key_allowed_ = true;
          closeIndents(first);
        }
        i = first;
      }
    }
    scanTokens(i);
  }

  bool documentMarker() const {
    return line_.size() >= 3 && (line_.substr(0, 3) == "---" || line_.substr(0, 3) == "...") &&
           blankOrEnd(3);
  }

  // The block collections that a line starting at `column` closes.
  void closeIndents(std::size_t column) {
    const int c = static_cast<int>(column);
    const bool entry = at(column) == '-' && blankOrEnd(column + 1);
    while (!indents_.empty()) {
      const Indent& top = indents_.back();
      if (top.column < c || (top.column == c && !(top.list && !entry))) break;
      indents_.pop_back();
    }
  }

  void openIndent(int column, bool list) {
    // A list may sit at the column of its parent map's keys.
    if (indents_.empty() || column > indents_.back().column ||
        (list && column == indents_.back().column && !indents_.back().list)) {
      indents_.push_back({column, list});
    }
  }

  void startNode(std::size_t i) {
    if (flow_depth_ == 0 && key_column_ < 0) {
      key_column_ = static_cast<int>(i);
      node_key_allowed_ = key_allowed_;
    }
  }

  void scanTokens(std::size_t i) {
    while (true) {
      while (i < line_.size() && isBlank(line_[i])) ++i;
      if (i >= line_.size()) return;
      const char c = line_[i];
      const bool flow = flow_depth_ > 0;
      if (c == '#') return;  // a comment (a plain scalar's " #" ends it before this)
      if (c == ',') {
        if (!flow) {
          found_ = TextPosition{line_number_, static_cast<int>(i)};
          return;
        }
        ++i;
      } else if (c == '[' || c == '{') {
        startNode(i);
        ++flow_depth_;
        ++i;
      } else if (c == ']' || c == '}') {
        if (flow) --flow_depth_;
        ++i;
      } else if (c == '"' || c == '\'') {
        startNode(i);
        quote_ = c;
        i = skipQuoted(i + 1);
        if (quote_ != 0) return;
      } else if ((c == '|' || c == '>') && !flow) {
        block_scalar_ = true;  // the rest of the line is its header and a comment
        block_parent_ = topIndent();
        block_indent_ = -1;
        return;
      } else if (c == '&' || c == '*' || c == '!') {
        startNode(i);
        i = skipProperty(i);
      } else if ((c == '-' || c == '?') && blankOrEnd(i + 1)) {
        if (!flow) {
          openIndent(static_cast<int>(i), c == '-');
          key_column_ = -1;
          key_allowed_ = true;
        }
        ++i;
      } else if (c == ':' && (blankOrEnd(i + 1) || (flow && isFlowIndicator(at(i + 1))))) {
        if (!flow) {
          openIndent(key_column_ >= 0 ? key_column_ : static_cast<int>(i), false);
          key_column_ = -1;
          key_allowed_ = false;
        }
        ++i;
      } else {
        startNode(i);
        const int node_column = key_column_;
        const int plain_column = static_cast<int>(i);
        i = skipPlain(i);
        if (i >= line_.size()) {
          plain_ = flow ? Plain::Flow : Plain::Block;
          // Continuation lines go deeper than the enclosing collection and, as yaml-cpp
          // reads it, than a token before the scalar on its line (an anchor, a tag, a
          // quoted scalar) that began where a key could begin, at the start of a line or
          // after "- ": after "&a x" at column 0, a line at column 0 is no continuation;
          // after "k: &a x" or "--- &a x" it is.
          plain_parent_ = topIndent();
          if (!flow && node_key_allowed_ && node_column > plain_parent_ &&
              node_column < plain_column) {
            plain_parent_ = node_column;
          }
          return;
        }
      }
    }
  }

  // From inside a quoted scalar (quote_ set) at i: past its closing quote (quote_ cleared),
  // or the end of the line (quote_ kept).
  std::size_t skipQuoted(std::size_t i) {
    while (i < line_.size()) {
      const char c = line_[i];
      if (quote_ == '"' && c == '\\') {
        i += 2;
      } else if (c == quote_) {
        if (quote_ == '\'' && at(i + 1) == '\'') {
          i += 2;  // '' stands for one quote
        } else {
          quote_ = 0;
          return i + 1;
        }
      } else {
        ++i;
      }
    }
    return line_.size();
  }

  // An anchor, alias or tag: up to a blank or a flow indicator ("!<...>" up to its '>').
  std::size_t skipProperty(std::size_t i) const {
    if (line_[i] == '!' && at(i + 1) == '<') {
      const std::size_t close = line_.find('>', i);
      return close == std::string_view::npos ? line_.size() : close + 1;
    }
    ++i;
    while (i < line_.size() && !isBlank(line_[i]) && !isFlowIndicator(line_[i])) ++i;
    return i;
  }

  // A plain scalar from i to where it ends on this line: a comment (" #"), a value indicator
  // (": " or ':' at the end) and, in a flow collection, a flow indicator.
  std::size_t skipPlain(std::size_t i) const {
    const bool flow = flow_depth_ > 0;
    for (; i < line_.size(); ++i) {
      const char c = line_[i];
      if (c == '#' && i > 0 && isBlank(line_[i - 1])) return i;
      if (c == ':' && (blankOrEnd(i + 1) || (flow && isFlowIndicator(at(i + 1))))) return i;
      if (flow && isFlowIndicator(c)) return i;
    }
    return i;
  }
};

}  // namespace

std::optional<TextPosition> findNul(const std::string& text) {
  const std::size_t nul = text.find('\0');
  if (nul == std::string::npos) return std::nullopt;
  const std::size_t line_start = text.rfind('\n', nul);
  TextPosition at;
  for (std::size_t i = 0; i < nul; ++i) at.line += text[i] == '\n' ? 1 : 0;
  at.column = static_cast<int>(line_start == std::string::npos ? nul : nul - line_start - 1);
  return at;
}

std::optional<TextPosition> findStrayComma(const std::string& text) {
  return TextScan(text).run();
}

}  // namespace walk::detail
