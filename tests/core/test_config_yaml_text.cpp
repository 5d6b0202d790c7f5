// The check of a YAML text before yaml-cpp reads it (libwalk/src/config/yaml_text_check.cpp):
// a ',' outside every flow collection, on which yaml-cpp 0.7's YAML::LoadAll loops forever
// (allocating), is rejected with the file, line and column of the comma; commas inside
// values, comments and flow collections load as YAML defines them.
#include <gtest/gtest.h>

#include <string>

#include "support/error_of.hpp"
#include "walk/core/config/config.hpp"
#include "walk/core/error.hpp"

namespace {

using walk::ConfigFile;
using walk::test::errorOf;

// "<line>:<column>" (1-based) of the character at `offset` of `text`.
std::string lineColumn(const std::string& text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

TEST(ConfigYamlText, StrayCommaIsRejectedAtItsPosition) {
  // Each text has one stray comma, its last one. Without the check, each makes yaml-cpp
  // 0.7 (Debian 12) loop in YAML::LoadAll, so a failure of the check is a hang of the test.
  const char* texts[] = {
      ",",                                     // a document that is only a comma
      "  \t,",                                 // after blanks
      "# a comment\n,",                        // after a comment line
      "[1, 2],",                               // after a flow list
      "{a: 1, b: [2, 3]} ,",                   // after a flow map
      "\"a, b\",",                             // after a double-quoted scalar
      "'it''s, a', ",                          // after a single-quoted scalar
      "&anchor ,",                             // after an anchor
      "!!str,",                                // after a tag
      "&a a\n,",                               // an anchored plain scalar does not go on at column 0
      " !t a\n,",                              // nor a tagged one
      "\"\"g\n,",                               // nor one after a quoted scalar on its line
      "- a\n- b\n,",                           // a line at the list's column that is no entry
      "- a: 1\n  b: [x, y]\n,",                // the same, list of maps
      "- ? a\n  : b\n,",                       // the same, explicit key
      "- |\n  text\n,",                        // after a block scalar in a list
      "--- ,",                                 // after a document start
      "---\n,",
      "a: 1\n...\n,",                          // after a document end
      "... ,",
      "\xEF\xBB\xBF,",                         // after a byte order mark
      "- macro: m\n  condition:\n    (a in (\n\"x\",\n    \"y\"\n    )\n",  // the Falco report
  };
  for (const std::string text : texts) {
    SCOPED_TRACE(text);
    // The first stray comma: in the Falco report the one after "x" on line 4, else the last.
    const std::size_t falco = text.find("\"x\",");
    const std::size_t comma = falco != std::string::npos ? falco + 3 : text.rfind(',');
    // A byte order mark is no column.
    const std::size_t bom = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
    const std::string e = errorOf([&] { ConfigFile::parse(text, "stray.yaml"); });
    EXPECT_CONTAINS(e, "stray.yaml:" + lineColumn(text.substr(bom), comma - bom) +
                           ": malformed YAML: a ','");
  }
}

TEST(ConfigYamlText, NulCharacterIsRejectedAtItsPosition) {
  // yaml-cpp reads a text that starts with a NUL as UTF-16: "\0," is a stray comma (a hang).
  using namespace std::string_literals;
  EXPECT_CONTAINS(errorOf([] { ConfigFile::parse("\0,"s, "nul.yaml"); }),
                  "nul.yaml:1:1: malformed YAML: a NUL character");
  EXPECT_CONTAINS(errorOf([] { ConfigFile::parse("\xFF\xFE,\0"s, "nul.yaml"); }),
                  "nul.yaml:1:4: malformed YAML: a NUL character");
  EXPECT_CONTAINS(errorOf([] { ConfigFile::parse("a: 1\nb: \"x\0y\"\n"s, "nul.yaml"); }),
                  "nul.yaml:2:6: malformed YAML: a NUL character");
}

TEST(ConfigYamlText, StrayCommaOfAnOverrideIsRejected) {
  ConfigFile f = ConfigFile::parse("a: 1\n", "f.yaml");
  const std::string e = errorOf([&] { f.applyOverride("a=[1, 2],"); });
  EXPECT_CONTAINS(e, "command-line override 'a=[1, 2],'");
  EXPECT_CONTAINS(e, "column 7 of the value");
}

TEST(ConfigYamlText, CommasOfValuesCommentsAndFlowCollectionsLoad) {
  // The values YAML 1.2 gives these texts.
  const ConfigFile f = ConfigFile::parse(
      "plain: b, c\n"                  // a plain scalar in a block context may hold commas
      "list: [1, 2]\n"
      "map: {x: 1, y: 2}\n"
      "single: 'x, y'\n"
      "double: \"x, y\"\n"
      "# a comment, with a comma\n"
      "commented: z # trailing, comment\n"
      "literal: |\n  x,\n  , y\n"      // a block scalar's lines, commas first or not
      "folded_on: x\n  , y\n"          // a continuation line deeper than the key
      "flow_lines: [a\n  , b]\n"       // a comma starting a line inside a flow list
      "entries:\n  - p, q\n  - &r r\n     , s\n",  // deeper than the anchor
      "commas.yaml");
  const auto r = f.root();
  EXPECT_EQ(r.child("plain").as<std::string>(), "b, c");
  EXPECT_EQ(r.child("list").size(), 2u);
  EXPECT_EQ(r.child("map").size(), 2u);
  EXPECT_EQ(r.child("single").as<std::string>(), "x, y");
  EXPECT_EQ(r.child("double").as<std::string>(), "x, y");
  EXPECT_EQ(r.child("commented").as<std::string>(), "z");
  EXPECT_EQ(r.child("literal").as<std::string>(), "x,\n, y\n");
  EXPECT_EQ(r.child("folded_on").as<std::string>(), "x , y");
  ASSERT_EQ(r.child("flow_lines").size(), 2u);
  EXPECT_EQ(r.child("flow_lines")[1].as<std::string>(), "b");
  ASSERT_EQ(r.child("entries").size(), 2u);
  EXPECT_EQ(r.child("entries")[0].as<std::string>(), "p, q");
  EXPECT_EQ(r.child("entries")[1].as<std::string>(), "r , s");
  r.ignoreAll();

  // A top-level plain scalar goes on at any column, also after "--- &a"; a value after
  // "k: &a" at any column deeper than the key.
  EXPECT_EQ(ConfigFile::parse("x\n, y", "top.yaml").root().as<std::string>(), "x , y");
  EXPECT_EQ(ConfigFile::parse("--- &a x\n, y", "top.yaml").root().as<std::string>(), "x , y");
  const ConfigFile k = ConfigFile::parse("k: &a x\n , y\n", "key.yaml");
  EXPECT_EQ(k.root().child("k").as<std::string>(), "x , y");
  k.root().ignoreAll();
}

}  // namespace
