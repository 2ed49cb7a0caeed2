// RFC 4180 tokenizer with positions; see include/gyropanel/model/csv.hpp for the dialect.
#include "gyropanel/model/csv.hpp"

#include <string>

#include "gyropanel/model/text_util.hpp"

namespace gyropanel::csv {
namespace {

std::string pos_text(Position p) { return "line " + std::to_string(p.line) + " col " + std::to_string(p.column); }

// A setting line that a spreadsheet quoted because it holds a comma: one quoted field whose
// text starts with "#!", on one line, then only the empty cells the spreadsheet pads with.
// `rest` starts at the opening quote; the scan stops at the line's end.
bool is_quoted_setting_line(std::string_view rest) {
  std::size_t i = 1;
  while (i < rest.size() && is_blank(rest[i])) ++i;
  if (rest.substr(i, 2) != "#!") return false;
  for (; i < rest.size() && !is_break(rest[i]); ++i) {
    if (rest[i] != '"') continue;
    if (i + 1 >= rest.size() || rest[i + 1] != '"') break;  // the closing quote
    ++i;
  }
  if (i >= rest.size() || is_break(rest[i])) return false;  // not closed on this line
  for (++i; i < rest.size() && !is_break(rest[i]); ++i)
    if (rest[i] != ',' && !is_blank(rest[i])) return false;
  return true;
}

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {
    if (text_.starts_with(kUtf8Bom)) {
      doc_.has_bom = true;
      cursor_.pos = kUtf8Bom.size();
    }
  }

  Document run() {
    while (!at_end()) {
      const State line_start = cursor_;
      skip_blanks();
      if (at_end()) break;
      if (is_break(cur())) {  // blank line
        consume_break();
        continue;
      }
      if (cur() == '#' || (cur() == '"' && is_quoted_setting_line(text_.substr(cursor_.pos)))) {
        read_comment(line_start);
        continue;
      }
      cursor_ = line_start;  // leading blanks belong to the first field
      if (!read_record()) break;
    }
    return std::move(doc_);
  }

 private:
  struct State {
    std::size_t pos = 0;
    Position at;
  };

  bool at_end() const { return cursor_.pos >= text_.size(); }
  char cur() const { return text_[cursor_.pos]; }
  Position here() const { return cursor_.at; }

  void advance() {
    if (!is_continuation(text_[cursor_.pos])) ++cursor_.at.column;
    ++cursor_.pos;
  }
  void skip_blanks() {
    while (!at_end() && is_blank(cur())) advance();
  }
  // Consumes LF, CR LF or a lone CR; appends the raw bytes to `out` when given.
  void consume_break(std::string* out = nullptr) {
    const bool crlf = cur() == '\r' && cursor_.pos + 1 < text_.size() && text_[cursor_.pos + 1] == '\n';
    if (!seen_break_) {
      seen_break_ = true;
      doc_.crlf = crlf;
    }
    const std::size_t n = crlf ? 2 : 1;
    if (out) out->append(text_.substr(cursor_.pos, n));
    cursor_.pos += n;
    ++cursor_.at.line;
    cursor_.at.column = 1;
  }

  void problem(Position at, std::string message) {
    ++doc_.problem_count;
    if (doc_.problems.size() < static_cast<std::size_t>(kMaxProblems))
      doc_.problems.push_back({at, std::move(message)});
  }

  void read_comment(const State& line_start) {
    while (!at_end() && !is_break(cur())) advance();
    doc_.comments.push_back(
        {line_start.at.line, std::string(text_.substr(line_start.pos, cursor_.pos - line_start.pos))});
    if (!at_end()) consume_break();
  }

  // Returns false when parsing must stop (a second unterminated quote, see read_quoted).
  bool read_record() {
    Record record;
    record.line = here().line;
    record.fields.reserve(last_width_);  // tables are rectangular; saves regrowing
    for (;;) {
      Field field;
      if (!read_field(field)) return false;
      record.fields.push_back(std::move(field));
      if (at_end()) break;
      if (cur() == ',') {
        advance();
        continue;
      }
      consume_break();  // read_field stops only at ',', a line break or the end
      break;
    }
    last_width_ = record.fields.size();
    doc_.records.push_back(std::move(record));
    return true;
  }

  bool read_field(Field& field) {
    const State start = cursor_;
    skip_blanks();
    if (!at_end() && cur() == '"') return read_quoted(field);
    cursor_ = start;
    field.start = here();
    read_unquoted_rest(field.text);
    return true;
  }

  // Reads up to ',' or a line break; a quote here is kept literally and reported once,
  // unless the caller already reported this field.
  void read_unquoted_rest(std::string& text, bool reported = false) {
    const std::size_t from = cursor_.pos;
    while (!at_end() && cur() != ',' && !is_break(cur())) {
      if (cur() == '"' && !reported) {
        reported = true;
        problem(here(),
                "quote in the middle of an unquoted field; quote the whole field "
                "and write the quote as \"\"");
      }
      advance();
    }
    text.append(text_.substr(from, cursor_.pos - from));
  }

  bool read_quoted(Field& field) {
    field.quoted = true;
    field.start = here();
    const State open = cursor_;
    advance();  // the opening quote
    for (;;) {
      if (at_end()) return recover_unterminated(field, open);
      const char c = cur();
      if (c == '"') {
        advance();
        if (at_end() || cur() != '"') break;  // closing quote
        field.text.push_back('"');
        advance();
      } else if (is_break(c)) {
        consume_break(&field.text);
      } else {
        field.text.push_back(c);
        advance();
      }
    }
    skip_blanks();
    if (!at_end() && cur() != ',' && !is_break(cur())) {
      problem(here(),
              "text after the closing quote of a quoted field (a quote inside a "
              "quoted field is written as \"\")");
      read_unquoted_rest(field.text, /*reported=*/true);
    }
    return true;
  }

  // No closing quote before the end: report it, then read the field as if unquoted from
  // just after the quote to the end of its line, so later lines are still checked. The
  // quotes after it all came in "" pairs, so this cannot happen twice; the guard keeps the
  // parse linear even if that reasoning were wrong.
  bool recover_unterminated(Field& field, const State& open) {
    problem(open.at, "unterminated quoted field (quote opened at " + pos_text(open.at) + ")");
    if (rescued_) return false;
    rescued_ = true;
    cursor_ = open;
    advance();
    field.text.clear();
    read_unquoted_rest(field.text);
    return true;
  }

  std::string_view text_;
  State cursor_;
  Document doc_;
  bool seen_break_ = false;
  bool rescued_ = false;
  std::size_t last_width_ = 1;
};

}  // namespace

Document parse(std::string_view text) { return Parser(text).run(); }

std::string escape_field(std::string_view text) {
  const bool needs_quotes =
      text.find_first_of(",\"\r\n") != std::string_view::npos ||
      (!text.empty() && (text.front() == '#' || is_blank(text.front()) || is_blank(text.back()))) ||
      text.starts_with(kUtf8Bom);
  if (!needs_quotes) return std::string(text);
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

Position position_of(std::string_view text, std::size_t offset) { return positions_of(text, {offset}).front(); }

std::vector<Position> positions_of(std::string_view text, const std::vector<std::size_t>& offsets) {
  std::vector<Position> out;
  out.reserve(offsets.size());
  Position p;
  std::size_t i = text.starts_with(kUtf8Bom) ? kUtf8Bom.size() : 0;
  for (const std::size_t offset : offsets) {
    for (; i < offset && i < text.size(); ++i) {
      const char c = text[i];
      if (c == '\n' || (c == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))) {
        ++p.line;
        p.column = 1;
      } else if (c != '\r' && !is_continuation(c)) {
        ++p.column;
      }
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace gyropanel::csv
