// maps/input: the checks every loader shares (one YAML document, no duplicated keys, no key
// without its colon, regular files of bounded size).
#include "maps/input.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <fstream>
#include <string>

#include "method/errors.h"

namespace planbench::maps {
namespace {

int RefusedAt(const std::string& text) {
  try {
    LoadYamlDocument(text, "t.yaml");
  } catch (const method::ConfigError& e) {
    return e.line();
  }
  return -1;
}

TEST(Input, ADuplicatedKeyAnywhereInTheTreeIsRefusedAtItsSecondLine) {
  EXPECT_EQ(RefusedAt("a: 1\nb:\n  - {x: 1}\n  - {y: 2,\n     y: 3}\n"), 5);
  EXPECT_EQ(RefusedAt("a:\n  b: 1\n  c: 2\n  b: 3\n"), 4);
  EXPECT_EQ(RefusedAt("a: 1\nb: {x: 1}\nc: [1, 2]\n"), -1);
}

TEST(Input, AKeyWithoutItsColonIsRefusedButAnEmptyValueIsNot) {
  EXPECT_EQ(RefusedAt("a: 1\nb"), 2);
  EXPECT_EQ(RefusedAt("a: {x, y: 1}\n"), 1);
  EXPECT_EQ(RefusedAt("a: 1\nb:\n\"c\":\nd: ~\n"), -1);
}

TEST(Input, AStrayCommaIsRefusedBeforeYamlCppLoopsOnIt) {
  // yaml-cpp 0.7 never returns from these (found by tests/fuzz/experiment_fuzz.cc).
  EXPECT_EQ(RefusedAt(", x"), 1);
  EXPECT_EQ(RefusedAt("# a comment\n, potential_field: \"reward+init\"}}\n  - {a: 1}\n"), 2);
  EXPECT_EQ(RefusedAt("- {a: 1}\n, b}}\n"), 2);
  // Commas inside collections, quotes and comments are fine.
  EXPECT_EQ(RefusedAt("a: [1\n  , 2]\nb: \"x\n, y\"\nc: it's, fine # , no\n"), -1);
}

TEST(Input, ACommaAfterACompleteTopLevelNodeIsRefusedBeforeYamlCppLoopsOnIt) {
  // yaml-cpp 0.7 reads each of these as endless empty documents (tests/fuzz found them after
  // an anchor, a quoted scalar and a flow collection; upstream yaml-cpp issue 1040).
  EXPECT_EQ(RefusedAt("&a ,"), 1);
  EXPECT_EQ(RefusedAt("!tag ,"), 1);
  EXPECT_EQ(RefusedAt("\"a\" ,"), 1);
  EXPECT_EQ(RefusedAt("'a',"), 1);
  EXPECT_EQ(RefusedAt("[a],"), 1);
  EXPECT_EQ(RefusedAt(" ,"), 1);
  // A ',' inside a plain scalar is text, in a block or after a line break.
  EXPECT_EQ(RefusedAt("a, b"), -1);
  EXPECT_EQ(RefusedAt("a\n, b"), -1);
  try {
    LoadYamlDocument("# x\n{x: &a [1]} ,", "t.yaml");
    FAIL() << "accepted";
  } catch (const method::ConfigError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:2: malformed YAML: a ',' outside any [ ] or { }");
  }
}

TEST(Input, ANulByteIsRefusedAtItsOffset) {
  // yaml-cpp would read a leading NUL as UTF-16 or UTF-32 and loop on the ',' it decodes.
  try {
    LoadYamlDocument(std::string("a: 1\nb: \0,,", 11), "t.yaml");
    FAIL() << "accepted";
  } catch (const method::ConfigError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:2: a NUL byte at byte offset 8: not a YAML text file (UTF-8)");
  }
}

TEST(Input, ASecondDocumentIsRefusedAtItsLine) {
  EXPECT_EQ(RefusedAt("a: 1\n---\nb: 2\n"), 3);
  EXPECT_EQ(RefusedAt("a: 1\n...\nb: 2\n"), 3);
  EXPECT_EQ(RefusedAt("a: 1\n---\n"), 3);
  EXPECT_EQ(RefusedAt("---\na: 1\n"), -1);
  EXPECT_EQ(RefusedAt("a: 1\n...\n"), -1);
  EXPECT_EQ(RefusedAt("\"a\"\n# x\n...   \n# y\n\"b\"\n"), 5);
}

TEST(Input, ASecondNodeWithNoDocumentStartIsRefusedAsMalformed) {
  // yaml-cpp 0.7 reads `"a" "b"` as two documents; YAML needs a '---' between them.
  try {
    LoadYamlDocument("\"a\"\n  \"b\"", "t.yaml");
    FAIL() << "accepted";
  } catch (const method::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:2: malformed YAML: a second node"),
              std::string::npos)
        << e.what();
  }
}

TEST(Input, AliasesAreCheckedOnceNotExpanded) {
  // Nine levels of ten aliases: a billion nodes if expanded; checked in a moment.
  std::string text = "a0: &a0 [1, 2]\n";
  for (int i = 1; i < 10; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", *a" : "*a") + std::to_string(i - 1);
    text += "]\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(RefusedAt(text), -1);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

TEST(Input, AMissingKeysLineIsTheFallbackNotAnException) {
  const YAML::Node root = LoadYamlDocument("a: 1\nb: 2\n", "t.yaml");
  EXPECT_EQ(YamlLine(root["b"], 7), 2);
  EXPECT_EQ(YamlLine(root["missing"], 7), 7);
}

TEST(Input, OnlyRegularFilesOfBoundedSizeAreRead) {
  EXPECT_THROW(ReadInputFile("/dev/zero", "scene file"), method::ConfigError);
  EXPECT_THROW(ReadInputFile("/", "scene file"), method::ConfigError);
  EXPECT_THROW(ReadInputFile("/no/such/file", "scene file"), method::ConfigError);
  const std::string path = ::testing::TempDir() + "/input_test.txt";
  std::ofstream(path) << "0123456789";
  EXPECT_EQ(ReadInputFile(path, "scene file"), "0123456789");
  try {
    ReadInputFile(path, "scene file", 5);
    FAIL() << "a file over the limit was read";
  } catch (const method::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("is 10 bytes; the largest scene file read is 5 bytes"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace planbench::maps
