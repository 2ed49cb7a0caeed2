#include "gyropanel/model/toml_guard.hpp"

namespace gyropanel {
namespace {

bool is_refused(unsigned char c) { return c >= 0x80 || c == 0x7F || (c < 0x20 && c != '\t' && c != '\n' && c != '\r'); }

}  // namespace

std::optional<Diagnostic> find_non_ascii_outside_toml_strings(std::string_view text, const std::string& file_name) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (is_refused(c)) {
      const std::string message =
          c >= 0x80 ? "a character beyond ASCII: write it as a \\uXXXX escape in a \"basic string\" (gyropanel's "
                      "TOML reader takes ASCII only)"
                    : "a control character, which TOML allows nowhere";
      return Diagnostic{file_name, line, column, Severity::Error, message};
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::nullopt;
}

}  // namespace gyropanel
