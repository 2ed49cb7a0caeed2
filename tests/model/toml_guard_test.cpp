// Non-ASCII characters outside TOML strings are refused before toml++ sees them (its
// whitespace test has undefined behaviour there); inside strings and comments they are text.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/toml_guard.hpp"

namespace gyropanel {
namespace {

std::string located(std::string_view text) {
  const std::optional<Diagnostic> d = find_non_ascii_outside_toml_strings(text, "f.toml");
  return d ? format_diagnostic(*d).substr(0, format_diagnostic(*d).find(": error")) : "none";
}

TEST(TomlGuard, FindsANonAsciiCharacterOutsideStringsAtItsColumn) {
  EXPECT_EQ(located("title = 1\ncaf\xc3\xa9 = 2\n"), "f.toml:2:4");
  EXPECT_EQ(located("a = \"\xc3\xa9\" \xc3\xa9\n"), "f.toml:1:9");  // after the string: columns count characters
  EXPECT_EQ(located("t = 1 \xef\xba\xbf\n"), "f.toml:1:7");
}

TEST(TomlGuard, LeavesStringsAndCommentsAlone) {
  EXPECT_EQ(located("a = \"caf\xc3\xa9 \\\" \xc3\xa9\"  # \xc3\xa9t\xc3\xa9\n"), "none");
  EXPECT_EQ(located("a = 'caf\xc3\xa9'\nb = \"\"\"\n\xc3\xa9 \"\" \xc3\xa9\"\"\"\nc = '''\n\xc3\xa9'''\n"), "none");
  EXPECT_EQ(located("\"k\xc3\xa9y\" = 1\n"), "none");              // a quoted key
  EXPECT_EQ(located("a = \"open\n\xc3\xa9 = 1\n"), "f.toml:2:1");  // a one-line string ends with its line
}

TEST(TomlGuard, AProfileWithANonAsciiKeyIsALocatedErrorNotACrash) {
  const ProfileReadResult r = read_aircraft_profile_text("name = \"x\"\nm\xc3\xa4ss_kg = 3\n", "p.toml");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_THAT(format_diagnostic(r.diagnostics[0]),
              ::testing::StartsWith("p.toml:2:2: error: a character outside ASCII"));
}

}  // namespace
}  // namespace gyropanel
