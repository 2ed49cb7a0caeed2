#include "gyropanel/model/toml_guard.hpp"

namespace gyropanel {
namespace {

// Scans TOML text for what toml++ must not see: strings (basic, literal, multi-line) and
// comments are skipped whole.
class Scanner {
 public:
  explicit Scanner(std::string_view s) : s_(s) {}

  // The offset of the first non-ASCII byte outside strings and comments, or npos.
  std::size_t first_outside() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (static_cast<unsigned char>(c) >= 0x80) return i_;
      if (c == '#')
        skip_to_line_end();
      else if (starts("\"\"\""))
        skip_string("\"\"\"", true);
      else if (starts("'''"))
        skip_string("'''", false);
      else if (c == '"')
        skip_string("\"", true);
      else if (c == '\'')
        skip_string("'", false);
      else
        ++i_;
    }
    return std::string_view::npos;
  }

 private:
  bool starts(std::string_view w) const { return s_.substr(i_, w.size()) == w; }
  void skip_to_line_end() {
    while (i_ < s_.size() && s_[i_] != '\n') ++i_;
  }
  // Past the closing delimiter; a one-line string ends at the line's end if it is not closed.
  void skip_string(std::string_view delimiter, bool escapes) {
    const bool multi_line = delimiter.size() == 3;
    i_ += delimiter.size();
    while (i_ < s_.size()) {
      if (escapes && s_[i_] == '\\') {
        i_ += 2;
        continue;
      }
      if (!multi_line && s_[i_] == '\n') return;
      if (starts(delimiter)) {
        i_ += delimiter.size();
        while (multi_line && i_ < s_.size() && s_[i_] == delimiter[0]) ++i_;  // """a"""" ends with a quote
        return;
      }
      ++i_;
    }
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

}  // namespace

std::optional<Diagnostic> find_non_ascii_outside_toml_strings(std::string_view text, const std::string& file_name) {
  const std::size_t at = Scanner(text).first_outside();
  if (at == std::string_view::npos) return std::nullopt;
  int line = 1, column = 1;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++column;
    }
  }
  return Diagnostic{file_name, line, column, Severity::Error,
                    "a character outside ASCII outside a string or a comment: keys, numbers and names of "
                    "tables are ASCII in TOML (put text in quotes)"};
}

}  // namespace gyropanel
