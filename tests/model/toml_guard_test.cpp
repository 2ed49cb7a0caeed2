// gyropanel's TOML files are ASCII, checked before toml++ sees them (its whitespace test has
// undefined behaviour on characters beyond ASCII); text beyond ASCII is written as \u escapes.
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

TEST(TomlGuard, RefusesAnyCharacterBeyondAsciiAtItsLineAndColumn) {
  EXPECT_EQ(located("title = 1\ncaf\xc3\xa9 = 2\n"), "f.toml:2:4");
  EXPECT_EQ(located("a = \"caf\xc3\xa9\"\n"), "f.toml:1:9");        // in a string too: toml++ may scan it
  EXPECT_EQ(located("t = 1r':set\xef\xbb\xb9n\n"), "f.toml:1:12");  // the fuzzer's case
  EXPECT_EQ(located("t = 1\x01\n"), "f.toml:1:6");                  // a control character
}

TEST(TomlGuard, PassesAsciiWithEscapesTabsAndLineBreaks) {
  EXPECT_EQ(located("a = \"D\\u00fcsseldorf\"\t# a comment\r\nb = '''\nx'''\n"), "none");
}

TEST(TomlGuard, AProfileWithANonAsciiKeyIsALocatedErrorNotACrash) {
  const ProfileReadResult r = read_aircraft_profile_text("name = \"x\"\nm\xc3\xa4ss_kg = 3\n", "p.toml");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_THAT(format_diagnostic(r.diagnostics[0]),
              ::testing::StartsWith("p.toml:2:2: error: a character beyond ASCII"));
}

}  // namespace
}  // namespace gyropanel
