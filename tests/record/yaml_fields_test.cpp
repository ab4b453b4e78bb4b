// Tests record/src/yaml_fields.cpp on its own: the readers of single values (numbers with their
// sign conditions and bounds, whole numbers, lists, elbows, booleans, a contact's u), the
// map view (every unknown key in one message, duplicates, required keys), the one-line
// message of a file and of a mapping, and read_map's table mechanism on a table of the test's
// own. Values are checked against the numbers written in the texts, messages against the
// words the header documents.
#include "fingergait/record/yaml_fields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "fingergait/core/error.h"
#include "yaml_tree.h"

namespace fingergait::record::yaml {
namespace {

constexpr double kPi = std::numbers::pi;

// The message of what `read` throws ("" if nothing).
template <class Read>
std::string error_of(Read read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The value of "v: TEXT" as a field, with the tree that holds it.
struct Value {
  YNode root;
  Field field() const { return Field{&root.items[1], root.items[0].line, "v"}; }
};
Value value(const std::string& text) { return Value{internal::parse_tree("v: " + text + "\n")}; }

const Loader kFile("s.yaml", TextOrigin::file);

TEST(YamlFields, ShownQuotesAndShortensAfter40Characters) {
  const std::string forty(40, 'a');
  EXPECT_EQ(shown(forty), "'" + forty + "'");
  EXPECT_EQ(shown(forty + "b"), "'" + forty + "...'");
  EXPECT_EQ(shown(""), "''");
}

TEST(YamlFields, PathsJoinKeysAndIndices) {
  EXPECT_EQ(join("", "a"), "a");
  EXPECT_EQ(join("a", "b"), "a.b");
  EXPECT_EQ(index_path("a.b", 3), "a.b[3]");
  EXPECT_EQ(index_path("", 0), "[0]");
  EXPECT_EQ(join(index_path("f", 1), "u"), "f[1].u");
}

TEST(YamlFields, DescribeNamesEachKindOfNode) {
  const YNode root = internal::parse_tree("[~, [1], {a: 1}, x, 'x']\n");
  ASSERT_EQ(root.items.size(), 5u);
  EXPECT_EQ(describe(root.items[0]), "nothing (null)");
  EXPECT_EQ(describe(root.items[1]), "a list");
  EXPECT_EQ(describe(root.items[2]), "a map");
  EXPECT_EQ(describe(root.items[3]), "'x'");
  EXPECT_EQ(describe(root.items[4]), "the string 'x'");
}

TEST(YamlFields, MessagesNameTheSourceLineAndPathOrTheDocument) {
  EXPECT_EQ(error_of([] { kFile.fail(7, "a.b", "is wrong"); }), "s.yaml line 7: a.b: is wrong");
  EXPECT_EQ(error_of([] { kFile.fail(1, "", "is wrong"); }), "s.yaml line 1: (document): is wrong");
  const Loader mapping("<task>", TextOrigin::mapping);
  EXPECT_FALSE(mapping.cites_lines());
  EXPECT_EQ(error_of([&] { mapping.fail(7, "a.b", "is wrong"); }), "<task>: a.b: is wrong");
  // Control bytes anywhere in the message are escaped: it stays on one line.
  EXPECT_EQ(error_of([] { kFile.fail(2, "k", "got 'x\ny'"); }), "s.yaml line 2: k: got 'x\\x0ay'");
}

TEST(YamlFields, RealsKeepTheirSignConditionsAndBounds) {
  struct Ok {
    const char* text;
    Sign sign;
    double expected;
  };
  const Ok oks[] = {
      {"+1.5", Sign::any, 1.5},   {"-2.25", Sign::any, -2.25},        {"1e6", Sign::any, 1e6},
      {"-1e6", Sign::any, -1e6},  {"0", Sign::non_negative, 0.0},     {"1e-6", Sign::size, 1e-6},
      {"3", Sign::positive, 3.0}, {"1e-300", Sign::positive, 1e-300}, {"+0.5", Sign::size, 0.5},
  };
  for (const Ok& c : oks) {
    SCOPED_TRACE(c.text);
    const Value v = value(c.text);
    EXPECT_EQ(kFile.real(v.field(), c.sign), c.expected);
  }
  struct Bad {
    const char* text;
    Sign sign;
    const char* message;
  };
  const Bad bads[] = {
      {"+-1", Sign::any, "must be a number, got '+-1'"},
      {"0x10", Sign::any, "must be a number, got '0x10'"},
      {"1_000", Sign::any, "must be a number, got '1_000'"},
      {"'1'", Sign::any, "must be a number, got the string '1'"},
      {".INF", Sign::any, "must be finite, got '.INF'"},
      {"inf", Sign::any, "must be finite, got 'inf'"},
      {"1e-400", Sign::any, "is too close to zero to represent, got '1e-400'"},
      {"-1e400", Sign::any, "magnitude above 1e6 is absurd, got '-1e400'"},
      {"1000000.0000001", Sign::any, "magnitude above 1e6 is absurd, got '1000000.0000001'"},
      {"0", Sign::positive, "must be > 0, got 0"},
      {"-0.5", Sign::non_negative, "must be ≥ 0, got -0.5"},
      {"0", Sign::size, "must be > 0, got 0"},
      {"5e-7", Sign::size, "below 1e-6 is absurd for a length or a duration, got '5e-7'"},
  };
  for (const Bad& c : bads) {
    SCOPED_TRACE(c.text);
    const Value v = value(c.text);
    EXPECT_EQ(error_of([&] { kFile.real(v.field(), c.sign); }),
              std::string("s.yaml line 1: v: ") + c.message);
  }
}

TEST(YamlFields, DegreesAreConvertedWithOneRounding) {
  const Value one = value("30");
  EXPECT_EQ(kFile.degrees(one.field()), 30.0 * (kPi / 180.0));
  const Value two = value("[90, -45]");
  const std::array<double, 2> a = kFile.angles<2>(two.field());
  EXPECT_EQ(a[0], 90.0 * (kPi / 180.0));
  EXPECT_EQ(a[1], -45.0 * (kPi / 180.0));
  const Value three = value("[1, 2]");
  EXPECT_EQ(error_of([&] { kFile.reals<3>(three.field()); }),
            "s.yaml line 1: v: must be a list of 3 numbers, got 2");
}

TEST(YamlFields, WholeNumbersWithinTheirRange) {
  const Value plus = value("+7");
  EXPECT_EQ(kFile.integer(plus.field(), 0, 7), 7);
  const Value zero = value("-0");
  EXPECT_EQ(kFile.integer(zero.field(), 0, 1), 0);
  const Value low = value("-3");
  EXPECT_EQ(kFile.integer(low.field(), -3, 3), -3);
  EXPECT_EQ(error_of([&] { kFile.integer(low.field(), -2, 3); }),
            "s.yaml line 1: v: must be from -2 to 3, got -3");
  const Value huge = value("9223372036854775808");  // 2^63: beyond a long long
  EXPECT_EQ(error_of([&] { kFile.integer(huge.field(), 0, 10); }),
            "s.yaml line 1: v: must be from 0 to 10, got 9223372036854775808");
  for (const char* text : {"7.0", "1e3", "seven", "'7'", "[7]"}) {
    SCOPED_TRACE(text);
    const Value v = value(text);
    EXPECT_NE(error_of([&] {
                kFile.integer(v.field(), 0, 10000);
              }).find("v: must be a whole number, got "),
              std::string::npos);
  }
}

TEST(YamlFields, ElbowsBooleansAndContactParameters) {
  for (const char* text : {"1", "+1", "-1"}) {
    const Value v = value(text);
    EXPECT_EQ(kFile.elbow(v.field()), text[0] == '-' ? -1 : 1) << text;
  }
  const Value zero = value("0");
  EXPECT_EQ(error_of([&] { kFile.elbow(zero.field()); }),
            "s.yaml line 1: v: must be 1 or -1, got 0");

  const Value yes = value("true"), no = value("false");
  EXPECT_TRUE(kFile.boolean(yes.field()));
  EXPECT_FALSE(kFile.boolean(no.field()));
  const Value capital = value("True");
  EXPECT_EQ(error_of([&] { kFile.boolean(capital.field()); }),
            "s.yaml line 1: v: must be true or false, got 'True'");

  // u within one turn either way, 2π itself included.
  const Value turn = value("6.283185307179586");
  EXPECT_EQ(kFile.contact_u(turn.field()), 2.0 * kPi);
  const Value back = value("-6.283185307179586");
  EXPECT_EQ(kFile.contact_u(back.field()), -2.0 * kPi);
  const Value beyond = value("6.2832");
  EXPECT_NE(error_of([&] {
              kFile.contact_u(beyond.field());
            }).find("v: must be within [-2π, 2π]: u is in radians"),
            std::string::npos);
}

TEST(YamlFields, TextIsAnyScalar) {
  const Value plain = value("ellipse:4,2.5"), quoted = value("\"a b\"");
  EXPECT_EQ(kFile.text(plain.field()), "ellipse:4,2.5");
  EXPECT_EQ(kFile.text(quoted.field()), "a b");
  const Value list = value("[a]");
  EXPECT_EQ(error_of([&] { kFile.text(list.field()); }),
            "s.yaml line 1: v: must be text, got a list");
}

// A list's items are placed at their own lines; an empty item, which has no place of its own,
// at the line of the list's key.
TEST(YamlFields, ListItemsCarryTheirPathsAndLines) {
  const YNode root = internal::parse_tree(
      "x: 0\n"     // 1
      "v:\n"       // 2
      "  - 1\n"    // 3
      "  -\n"      // 4
      "  - 3\n");  // 5
  const Field f{&root.items[3], root.items[2].line, "v"};
  const std::vector<Field> items = kFile.list(f);
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(items[0].path, "v[0]");
  EXPECT_EQ(items[0].line, 3);
  EXPECT_EQ(items[1].path, "v[1]");
  EXPECT_EQ(items[1].line, 2);
  EXPECT_EQ(items[2].path, "v[2]");
  EXPECT_EQ(items[2].line, 5);
  EXPECT_EQ(error_of([&] { kFile.real(items[1]); }),
            "s.yaml line 2: v[1]: must be a number, got nothing (null)");
  const Field scalar{&root.items[1], 1, "x"};
  EXPECT_EQ(error_of([&] { kFile.list(scalar); }), "s.yaml line 1: x: must be a list, got '0'");
}

TEST(YamlFields, AMapViewReportsEveryUnknownKeyAtOnce) {
  const YNode root = internal::parse_tree(
      "m:\n"        // 1
      "  k: 1\n"    // 2
      "  x: 2\n"    // 3
      "  k2: 3\n"   // 4
      "  y: 4\n"    // 5
      "  z: 5\n");  // 6
  const Field m{&root.items[1], root.items[0].line, "m"};
  EXPECT_EQ(error_of([&] {
              MapView(kFile, m, {"k", "k2"});
            }),
            "s.yaml line 3: m.x: unknown key; also unknown: m.y (line 5), m.z (line 6) "
            "(expected one of: k, k2)");
  const Loader mapping("<d>", TextOrigin::mapping);
  EXPECT_EQ(error_of([&] {
              MapView(mapping, m, {"k", "k2"});
            }),
            "<d>: m.x: unknown key; also unknown: m.y, m.z (expected one of: k, k2)");
  // Known keys: looked up, required, counted.
  const MapView view(kFile, m, {"k", "x", "k2", "y", "z", "w"});
  EXPECT_EQ(view.size(), 5u);
  EXPECT_TRUE(view.has("k2"));
  EXPECT_FALSE(view.has("w"));
  const Field k2 = view.require("k2");
  EXPECT_EQ(k2.line, 4);
  EXPECT_EQ(k2.path, "m.k2");
  EXPECT_EQ(kFile.real(k2), 3.0);
  // A missing key is named at the map's line.
  EXPECT_EQ(error_of([&] { view.require("w"); }), "s.yaml line 1: m.w: missing (required)");
  // Not a map at all.
  const Field k{&root.items[1].items[1], 2, "m.k"};
  EXPECT_EQ(error_of([&] { MapView(kFile, k, {"a"}); }),
            "s.yaml line 2: m.k: must be a map, got '1'");
}

TEST(YamlFields, ADuplicatedKeyNamesTheLineOfItsFirst) {
  const YNode root = internal::parse_tree("a: 1\nb: 2\na: 3\n");
  const Field top{&root, root.line, ""};
  EXPECT_EQ(error_of([&] {
              MapView(kFile, top, {"a", "b"});
            }),
            "s.yaml line 3: a: duplicated key (first given at line 1)");
  // Unknown keys are reported before duplicates.
  const YNode both = internal::parse_tree("a: 1\na: 2\nq: 3\n");
  EXPECT_EQ(error_of([&] {
              MapView(kFile, Field{&both, 1, ""}, {"a"});
            }),
            "s.yaml line 3: q: unknown key (expected one of: a)");
}

TEST(YamlFields, EntryFindsAKeyOrStaysAtTheMap) {
  const YNode root = internal::parse_tree("m:\n  a: 1\n  b: 2\n");
  const Field m{&root.items[1], 1, "m"};
  const Field b = entry(m, "b");
  EXPECT_EQ(b.path, "m.b");
  EXPECT_EQ(b.line, 3);
  EXPECT_EQ(b.node, &root.items[1].items[3]);
  const Field none = entry(m, "c");
  EXPECT_EQ(none.node, m.node);
  EXPECT_EQ(none.path, "m");
}

// read_map on a table of the test's own: fields read in the table's order whatever the file's,
// a required one missing refused, an absent one's default from the fields before it, a rule
// run in front of the field it names.
struct Doc {
  double a = 0.0;
  double b = 0.0;
  std::string order;
  bool rule_saw_a = false;
};
constexpr std::array<FieldSpec<Doc>, 2> kDocFields{{
    {.key = "a",
     .read =
         [](const Loader& l, const Field& f, Doc& d) {
           d.a = l.real(f);
           d.order += "a";
         },
     .required = true},
    {.key = "b",
     .read =
         [](const Loader& l, const Field& f, Doc& d) {
           d.b = l.real(f);
           d.order += "b";
         },
     .absent = [](const Loader&, const MapView&, Doc& d) { d.b = 2.0 * d.a; }},
}};
constexpr std::array<MapRule<Doc>, 1> kDocRules{{
    {.before = "b",
     .check = [](const Loader&, const MapView&, Doc& d) { d.rule_saw_a = d.a != 0.0; }},
}};
constexpr MapSpec<Doc> kDocMap{kDocFields, kDocRules};

TEST(YamlFields, ReadMapReadsInTheTablesOrderWithDefaultsAndRules) {
  const YNode both = internal::parse_tree("b: 5\na: 3\n");
  Doc d;
  read_map(kFile, Field{&both, 1, ""}, kDocMap, d);
  EXPECT_EQ(d.order, "ab");
  EXPECT_EQ(d.a, 3.0);
  EXPECT_EQ(d.b, 5.0);
  EXPECT_TRUE(d.rule_saw_a);

  const YNode only_a = internal::parse_tree("a: 1.5\n");
  Doc e;
  read_map(kFile, Field{&only_a, 1, ""}, kDocMap, e);
  EXPECT_EQ(e.b, 3.0);  // the absent field's default: twice a

  const YNode only_b = internal::parse_tree("x: 0\nb: 1\n");
  Doc g;
  EXPECT_EQ(error_of([&] {
              read_map(kFile, Field{&only_b, 1, ""}, kDocMap, g);
            }),
            "s.yaml line 1: x: unknown key (expected one of: a, b)");
  const YNode no_a = internal::parse_tree("b: 1\n");
  EXPECT_EQ(error_of([&] {
              read_map(kFile, Field{&no_a, 1, ""}, kDocMap, g);
            }),
            "s.yaml line 1: a: missing (required)");
}

}  // namespace
}  // namespace fingergait::record::yaml
