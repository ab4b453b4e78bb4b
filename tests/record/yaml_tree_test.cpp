// Tests record/src/yaml_tree.cpp on its own: the tree it builds (every node's line, keys in
// their order with duplicates kept, quoted scalars told from plain ones) and its refusals,
// each with the line and the field path the parser had reached: anchors, tags, nesting past
// 16 levels, a second document, bytes that are not UTF-8 text, and files over 16 MiB. The
// lines and byte positions expected are counted by hand in the texts below.
#include "yaml_tree.h"

#include <gtest/gtest.h>

#include <string>

namespace fingergait::record::internal {
namespace {

// The refusal of parsing `text`; a refusal at line 0 with "accepted" when there is none.
TreeRefusal refusal_of(const std::string& text) {
  try {
    parse_tree(text);
  } catch (const TreeRefusal& r) {
    return r;
  }
  return TreeRefusal{0, "", "accepted"};
}

TEST(YamlTree, NodesKeepTheirLinesOrderDuplicatesAndQuoting) {
  const YNode root = parse_tree(
      "a: 1\n"                  // 1
      "b:\n"                    // 2
      "  - x\n"                 // 3
      "  - \"y\"\n"             // 4
      "  - ~\n"                 // 5
      "# a comment\n"           // 6
      "c: {d: 'q', e: null}\n"  // 7
      "a: 2\n");                // 8
  ASSERT_EQ(root.kind, YNode::Kind::map);
  EXPECT_EQ(root.line, 1);
  // Keys and values alternate, in the file's order, the duplicated key kept.
  ASSERT_EQ(root.items.size(), 8u);
  const char* const keys[] = {"a", "b", "c", "a"};
  const int key_lines[] = {1, 2, 7, 8};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(root.items[2 * k].kind, YNode::Kind::scalar);
    EXPECT_EQ(root.items[2 * k].value, keys[k]);
    EXPECT_EQ(root.items[2 * k].line, key_lines[k]);
  }
  EXPECT_EQ(root.items[1].value, "1");
  EXPECT_EQ(root.items[7].value, "2");
  EXPECT_EQ(root.items[7].line, 8);

  const YNode& list = root.items[3];
  ASSERT_EQ(list.kind, YNode::Kind::sequence);
  ASSERT_EQ(list.items.size(), 3u);
  EXPECT_EQ(list.items[0].value, "x");
  EXPECT_TRUE(list.items[0].plain);
  EXPECT_EQ(list.items[0].line, 3);
  EXPECT_EQ(list.items[1].value, "y");
  EXPECT_FALSE(list.items[1].plain);  // quoted: a string, never a number
  EXPECT_EQ(list.items[1].line, 4);
  EXPECT_EQ(list.items[2].kind, YNode::Kind::null);
  EXPECT_EQ(list.items[2].line, 5);

  const YNode& flow = root.items[5];
  ASSERT_EQ(flow.kind, YNode::Kind::map);
  EXPECT_EQ(flow.line, 7);
  ASSERT_EQ(flow.items.size(), 4u);
  EXPECT_EQ(flow.items[1].value, "q");
  EXPECT_FALSE(flow.items[1].plain);
  EXPECT_EQ(flow.items[3].kind, YNode::Kind::null);
}

TEST(YamlTree, AScalarDocumentAndAnExplicitDocumentMarkerAreOneDocument) {
  const YNode scalar = parse_tree("hello\n");
  EXPECT_EQ(scalar.kind, YNode::Kind::scalar);
  EXPECT_EQ(scalar.value, "hello");
  const YNode marked = parse_tree("---\nk: v\n...\n");
  ASSERT_EQ(marked.kind, YNode::Kind::map);
  ASSERT_EQ(marked.items.size(), 2u);
  EXPECT_EQ(marked.items[0].line, 2);
}

TEST(YamlTree, RefusalsNameTheLineAndTheFieldPathReached) {
  struct Case {
    const char* text;
    int line;
    const char* path;
    const char* what;
  };
  const Case cases[] = {
      {"a:\n  b:\n    c: &x 1\n", 3, "a.b.c", "YAML anchors (&name) are not allowed"},
      {"a: 1\nlist:\n  - 1\n  - &y [2]\n", 4, "list[1]", "YAML anchors (&name) are not allowed"},
      {"list:\n  - 1\n  - !!str 2\n", 3, "list[1]", "YAML tags are not allowed (got '"},
      {"a: !foo {b: 1}\n", 1, "a", "YAML tags are not allowed (got '!foo')"},
      {"a: !bar 'q'\n", 1, "a", "YAML tags are not allowed (got '!bar')"},
      {"a: 1\n---\nb: 2\n", 2, "", "a second YAML document is not allowed"},
      {"", 1, "", "the file is empty (no YAML document)"},
      {"# only a comment\n\n", 1, "", "the file is empty (no YAML document)"},
      // An unclosed list is found where the text ends: on line 3, after the last newline.
      {"m:\n  k: [1, 2\n", 3, "m.k[2]", "YAML syntax error: "},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const TreeRefusal r = refusal_of(c.text);
    EXPECT_EQ(r.line, c.line);
    EXPECT_EQ(r.path, c.path);
    EXPECT_EQ(r.what.rfind(c.what, 0), 0u) << r.what;
  }
}

TEST(YamlTree, AKeyWithAControlCharacterIsEscapedInThePath) {
  // "k\tz" (a tab, written as an escape in the double-quoted key) is named as k\x09z.
  const TreeRefusal r = refusal_of("\"k\\tz\":\n  v: &a 1\n");
  EXPECT_EQ(r.line, 2);
  EXPECT_EQ(r.path, "k\\x09z.v");
}

// The root counts as a level: a map and 15 lists inside it are 16 levels, one more list is
// one too many.
TEST(YamlTree, SixteenLevelsAreAllowedSeventeenAreNot) {
  const auto nested = [](int lists) {
    return "x: 1\na: " + std::string(static_cast<std::size_t>(lists), '[') +
           std::string(static_cast<std::size_t>(lists), ']') + "\n";
  };
  EXPECT_EQ(refusal_of(nested(15)).what, "accepted");
  const TreeRefusal r = refusal_of(nested(16));
  EXPECT_EQ(r.what, "nested deeper than 16 levels");
  EXPECT_EQ(r.line, 2);
  std::string path = "a";
  for (int k = 0; k < 15; ++k) path += "[0]";
  EXPECT_EQ(r.path, path);
}

TEST(YamlTree, TextMustBeUtf8WithoutControlBytes) {
  // Accepted: tab, CR LF, and well-formed UTF-8 of every length up to U+10FFFF.
  for (const std::string ok :
       {"a:\t1\r\nb: 2\r\n", "k: \xc3\xa9\n", "k: \xe2\x82\xac\n", "k: \xf0\x9f\x98\x80\n",
        "k: \xf4\x8f\xbf\xbf\n", "k: \xed\x9f\xbf\n"}) {
    SCOPED_TRACE(ok);
    EXPECT_EQ(refusal_of(ok).what, "accepted");
  }
  EXPECT_EQ(parse_tree("k: \xe2\x82\xac\n").items[1].value, "\xe2\x82\xac");
  // Refused at the first bad byte (1-based, counted from the start of the file).
  struct Case {
    std::string text;
    int byte;
    int line;
  };
  const Case cases[] = {
      {"a: 1\nb: \x01\n", 9, 2},
      {"a: 1\n\nc: \x7f\n", 10, 3},
      {std::string("k: \0", 4), 4, 1},
      {"k: \xc0\xaf\n", 4, 1},          // overlong 2-byte form
      {"k: \xc1\xbf\n", 4, 1},          // overlong 2-byte form
      {"k: \xe0\x80\x80\n", 4, 1},      // overlong 3-byte form
      {"k: \xed\xa0\x80\n", 4, 1},      // a UTF-16 surrogate
      {"k: \xf0\x80\x80\x80\n", 4, 1},  // overlong 4-byte form
      {"k: \xf4\x90\x80\x80\n", 4, 1},  // beyond U+10FFFF
      {"k: \xf5\x80\x80\x80\n", 4, 1},  // no such lead byte
      {"k: \x80\n", 4, 1},              // a continuation byte alone
      {"k: \xc3"
       "A\n",
       4, 1},                   // a lead byte without its continuation
      {"k: ab\xe2\x82", 6, 1},  // cut short by the end of the file
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const TreeRefusal r = refusal_of(c.text);
    EXPECT_EQ(r.what, "binary data (byte " + std::to_string(c.byte) + "), not a YAML text file");
    EXPECT_EQ(r.line, c.line);
    EXPECT_EQ(r.path, "");
  }
}

TEST(YamlTree, FilesOver16MiBAreRefusedBeforeParsing) {
  EXPECT_EQ(kMaxBytes, std::size_t{16} * 1024 * 1024);
  const std::string huge = "a: " + std::string(kMaxBytes, 'x');
  const TreeRefusal r = refusal_of(huge);
  EXPECT_EQ(r.line, 1);
  EXPECT_EQ(r.what, "the file is larger than 16 MiB; not a scenario");
}

}  // namespace
}  // namespace fingergait::record::internal
