// The TOML field reader shared by tools.toml and motion scripts: every
// message exact, since both documents promise them in their docs.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "app/toml_document.hpp"
#include "app/toml_fields.hpp"

namespace {

toml::table parse(const char* text) { return toml::parse(text); }

TEST(TomlFields, NumbersInRangeOrOneExactMessage) {
  const toml::table t = parse("a = 0.25\nb = 3\nc = \"x\"\nd = 1e7\n");
  const ts::TomlFields f(t, "f.toml: thing 'x': ");
  EXPECT_DOUBLE_EQ(*f.number("a", 0, 1), 0.25);
  EXPECT_DOUBLE_EQ(*f.number("b", 0, 5), 3.0);  // an integer is a number
  EXPECT_EQ(f.number("a", 0.5, 50).message(), "f.toml: thing 'x': a: value 0.25 out of range [0.5, 50]");
  EXPECT_EQ(f.number("d", 0, 1e6).message(), "f.toml: thing 'x': d: value 1e+07 out of range [0, 1e+06]");
  EXPECT_EQ(f.number("c", 0, 1).message(), "f.toml: thing 'x': c: expected a number");
  EXPECT_EQ(f.number("missing", 0, 1).message(), "f.toml: thing 'x': missing: missing");
  EXPECT_DOUBLE_EQ(*f.number("missing", 0, 1, 0.5), 0.5);
}

TEST(TomlFields, IntegersBooleansNames) {
  const toml::table t = parse("n = 180\nx = 1.5\nb = true\ns = \"\"\nname = \"grasper\"\n");
  const ts::TomlFields f(t, "m.toml: ");
  EXPECT_EQ(*f.integer("n", 0, 200), 180);
  EXPECT_EQ(f.integer("n", 0, 179).message(), "m.toml: n: value 180 out of range [0, 179]");
  EXPECT_EQ(f.integer("x", 0, 10).message(), "m.toml: x: expected an integer");
  EXPECT_EQ(f.integer("absent", 0, 10).message(), "m.toml: absent: missing");
  EXPECT_EQ(*f.integer("absent", 0, 10, 7), 7);
  EXPECT_TRUE(*f.boolean("b", false));
  EXPECT_FALSE(*f.boolean("absent", false));
  EXPECT_EQ(f.boolean("n", false).message(), "m.toml: n: expected true or false");
  EXPECT_EQ(*f.name("name"), "grasper");
  EXPECT_EQ(f.name("s").message(), "m.toml: s: expected a non-empty string");
  EXPECT_EQ(f.name("n").message(), "m.toml: n: expected a non-empty string");
  EXPECT_EQ(f.name("absent").message(), "m.toml: absent: missing");
}

TEST(TomlFields, FirstUnknownKeyIsNamed) {
  const toml::table t = parse("a = 1\nb = 2\n");
  const ts::TomlFields f(t, "f.toml: ");
  EXPECT_TRUE(f.onlyKnownKeys({"a", "b"}).ok());
  EXPECT_EQ(f.onlyKnownKeys({"a"}).message(), "f.toml: b: unknown key");
}

// toml++ quotes the character it choked on; a line break is written as \n so
// the error stays one line (found by tools/fuzz, corpus tool_spec/newline_in_boolean.toml).
// Found by fuzzing tool_spec (corpus tool_spec/name_with_line_break.toml): a
// name with a "\n" escape made a two-line message. A name is one line of text,
// and whatever a message quotes from the file is written with escapes.
TEST(TomlFields, NamesAreOneLineAndMessagesQuoteControlsAsEscapes) {
  const toml::table t = parse("name = \"gm\\n_x\"\nrole = \"per\\tx\"\n\"k\\ry\" = 1\n");
  const ts::TomlFields f(t, "tools.toml: tool '#1': ");
  EXPECT_EQ(f.name("name").message(),
            "tools.toml: tool '#1': name: 'gm\\n_x' holds a control character (a name is one line of text)");
  EXPECT_EQ(f.error("role", "'per\tx' is not one of grasper | scissors | other").message,
            "tools.toml: tool '#1': role: 'per\\tx' is not one of grasper | scissors | other");
  EXPECT_EQ(f.onlyKnownKeys({"name", "role"}).message(), "tools.toml: tool '#1': k\\ry: unknown key");
}

TEST(TomlDocument, SyntaxErrorsAreOneLine) {
  const auto r = ts::parseTomlDocument("hue = [200,[t\n.\n", "tools.toml");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message(), "tools.toml:1: Error while parsing boolean: expected 'true', saw 't\\n'");
}

}  // namespace
