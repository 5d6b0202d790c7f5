// Bounds of the YAML loader (issue 15): tiny documents load, an alias bomb, deep nesting and
// oversized texts or files fail with a walk::Error naming the source, at a bounded cost.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/error_of.hpp"
#include "walk/core/config/config.hpp"
#include "walk/core/error.hpp"

namespace {

using walk::ConfigFile;
using walk::test::errorOf;

// "a: &a [x * 10]", then each next key lists the previous alias 10 times: `levels` keys
// stand for 10^levels scalars in about 40 bytes per level.
std::string aliasBomb(int levels) {
  std::string text = "k0: &k0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < levels; ++i) {
    const std::string prev = "*k" + std::to_string(i - 1);
    std::string items;
    for (int j = 0; j < 10; ++j) items += (j ? ", " : "") + prev;
    text += "k" + std::to_string(i) + ": &k" + std::to_string(i) + " [" + items + "]\n";
  }
  return text;
}

TEST(ConfigLimits, TwoByteDocumentsLoad) {
  // The inputs on which the stack-use-after-scope of the map-key conversion fired under ASan.
  const ConfigFile a = ConfigFile::parse("a:", "two.yaml");
  EXPECT_TRUE(a.root().has("a"));
  EXPECT_TRUE(a.root().child("a").isNull());
  const ConfigFile b = ConfigFile::parse("{}", "two.yaml");
  EXPECT_EQ(b.root().size(), 0u);
}

TEST(ConfigLimits, AliasesExpandBelowTheNodeLimit) {
  // 3 levels: k2 holds 10 lists of 10 lists of 10 scalars, each alias copied in place.
  const ConfigFile f = ConfigFile::parse(aliasBomb(3), "aliases.yaml");
  const auto k2 = f.root().child("k2");
  ASSERT_EQ(k2.size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) {
    ASSERT_EQ(k2[i].size(), 10u);
    EXPECT_EQ(k2[i][9].size(), 10u);
    EXPECT_EQ(k2[i][9][9].as<std::string>(), "x");
  }
  f.root().ignoreAll();
  f.finish();
}

// Nodes of aliasBomb(levels) with its aliases expanded: the root map, then key k<i> holds
// (10^(i+2) - 1) / 9 nodes (a list of 10 copies of k<i-1>, k0 a list of 10 scalars).
std::size_t bombKeyNodes(int i) {
  std::size_t n = 1;  // k0's scalar
  for (int j = 0; j <= i; ++j) n = 1 + 10 * n;
  return n;
}

// The key path of the node numbered `index` (from 1, the root) in document order of
// aliasBomb(levels), found from the sizes above.
std::string bombNodePath(int levels, std::size_t index) {
  --index;  // the root
  int key = 0;
  while (key < levels && index > bombKeyNodes(key)) index -= bombKeyNodes(key++);
  std::string path = "k" + std::to_string(key);
  for (int level = key; index > 1; --level) {
    --index;  // the list itself
    const std::size_t item = level == 0 ? 1 : bombKeyNodes(level - 1);
    path += "[" + std::to_string((index - 1) / item) + "]";
    index = (index - 1) % item + 1;
  }
  return path;
}

// Seconds of the fastest of three runs of f.
template <class F>
double fastest(F&& f) {
  double best = 1e9;
  for (int r = 0; r < 3; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

// A document of exactly `nodes` nodes with its aliases expanded (nodes >= 3 + 10): the root
// map, "b: &b [x * 9]" (10 nodes), lists of up to 1000 aliases of b (1 + 10 per alias) and a
// list of plain scalars for the rest.
std::string documentOfNodes(std::size_t nodes) {
  std::string text = "b: &b [x, x, x, x, x, x, x, x, x]\n";
  std::size_t left = nodes - 1 - 10 - 1;  // root, b and the last list
  for (int k = 0; left >= 1 + 10 + 1; ++k) {
    const std::size_t aliases = std::min<std::size_t>(1000, (left - 1) / 10);
    text += "a" + std::to_string(k) + ": [*b";
    for (std::size_t j = 1; j < aliases; ++j) text += ", *b";
    text += "]\n";
    left -= 1 + 10 * aliases;
  }
  text += "rest: [";
  for (std::size_t j = 0; j < left; ++j) text += j ? ", x" : "x";
  return text + "]\n";
}

TEST(ConfigLimits, AliasBombIsRejectedByTheNodeCount) {
  // 9 levels: 10^9 scalars from about 500 bytes (7 s and 1.9 GB if they were all made).
  const std::string bomb = aliasBomb(9);
  ASSERT_LT(bomb.size(), 600u);
  const std::string e = errorOf([&] { ConfigFile::parse(bomb, "bomb.yaml"); });
  EXPECT_CONTAINS(e, "more than " + std::to_string(ConfigFile::kMaxNodes) + " nodes");
  // The message names the node that is one too many, and the line of its top key.
  const std::string path = bombNodePath(9, ConfigFile::kMaxNodes + 1);
  EXPECT_CONTAINS(e, "at key '" + path + "'");
  const int top_key = std::stoi(path.substr(1, path.find('[') - 1));
  EXPECT_CONTAINS(e, "bomb.yaml:" + std::to_string(top_key + 1) + ":");
}

TEST(ConfigLimits, TheNodeLimitIsExact) {
  ASSERT_EQ(bombKeyNodes(0), 11u);  // the sizes the helpers assume
  // Exactly kMaxNodes nodes load (most of them copies of one alias), one more does not.
  const std::string at_limit = documentOfNodes(ConfigFile::kMaxNodes);
  const ConfigFile f = ConfigFile::parse(at_limit, "limit.yaml");
  std::size_t nodes = 1 + 10;  // root and b
  for (int k = 0; f.root().has("a" + std::to_string(k)); ++k) {
    nodes += 1 + 10 * f.root().child("a" + std::to_string(k)).size();
  }
  nodes += 1 + f.root().child("rest").size();
  EXPECT_EQ(nodes, ConfigFile::kMaxNodes);  // the helper made what it says
  EXPECT_CONTAINS(errorOf([&] {
                    ConfigFile::parse(documentOfNodes(ConfigFile::kMaxNodes + 1), "over.yaml");
                  }),
                  "over.yaml:");
}

TEST(ConfigLimits, AnAliasBombIsRejectedBeforeItsNodesAreMade) {
  // Rejecting a bomb of 10^9 nodes costs less than a quarter of loading a document of
  // 111,111 (aliasBomb(5)): the nodes are counted, not made (making the first 250,000 of
  // them took about twice the time of the load).
  const std::string bomb = aliasBomb(9);
  const std::string five = aliasBomb(5);
  const double load = fastest([&] { ConfigFile::parse(five, "five.yaml"); });
  const double reject = fastest([&] {
    try {
      ConfigFile::parse(bomb, "bomb.yaml");
    } catch (const walk::Error&) {
    }
  });
  EXPECT_LT(reject, load / 4) << "reject " << reject << " s, load " << load << " s";
  // However many levels: 10^60 nodes in about 3 kB.
  const std::string huge = aliasBomb(60);
  EXPECT_CONTAINS(errorOf([&] { ConfigFile::parse(huge, "huge.yaml"); }), "nodes");
}

TEST(ConfigLimits, RecursiveAliasIsRejectedByTheDepth) {
  // yaml-cpp lets an alias refer to the list that holds it: a cycle, twice per level.
  const std::string e = errorOf([&] { ConfigFile::parse("a: &a [*a, *a]\n", "cycle.yaml"); });
  EXPECT_CONTAINS(e, "cycle.yaml");
  EXPECT_CONTAINS(e, "nested deeper than " + std::to_string(ConfigFile::kMaxDepth));
}

TEST(ConfigLimits, DeepNestingIsRejected) {
  auto nested = [](int depth) {
    return "k: " + std::string(static_cast<std::size_t>(depth), '[') +
           std::string(static_cast<std::size_t>(depth), ']') + "\n";
  };
  EXPECT_NO_THROW(ConfigFile::parse(nested(ConfigFile::kMaxDepth - 1), "deep.yaml"));
  const std::string e = errorOf([&] { ConfigFile::parse(nested(300), "deep.yaml"); });
  EXPECT_CONTAINS(e, "deep.yaml");
  EXPECT_CONTAINS(e, "nested deeper than 200");
  // Deeper than yaml-cpp's own parser guard (2000): its error, with the file name.
  EXPECT_CONTAINS(errorOf([&] { ConfigFile::parse(nested(5000), "deeper.yaml"); }),
                  "deeper.yaml");
  // Block style: one more indentation per level.
  std::string block;
  for (int i = 0; i < 250; ++i) block += std::string(static_cast<std::size_t>(i), ' ') + "k:\n";
  EXPECT_CONTAINS(errorOf([&] { ConfigFile::parse(block, "block.yaml"); }),
                  "nested deeper than 200");
}

TEST(ConfigLimits, OversizedTextAndFileAreRejected) {
  const std::string big(ConfigFile::kMaxBytes + 1, '#');  // one long comment
  const std::string e = errorOf([&] { ConfigFile::parse(big, "big.yaml"); });
  EXPECT_CONTAINS(e, "big.yaml");
  EXPECT_CONTAINS(e, std::to_string(ConfigFile::kMaxBytes + 1) + " bytes");

  const std::filesystem::path dir = std::filesystem::path(WALK_BINARY_DIR) / "test_config_limits";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "big.yaml").string();
  {
    std::ofstream out(path, std::ios::binary);
    out << big;
  }
  const std::string f = errorOf([&] { ConfigFile::load(path); });
  EXPECT_CONTAINS(f, path);
  EXPECT_CONTAINS(f, "bytes");
  std::filesystem::remove(path);
}

}  // namespace
