#pragma once
// The CSV layer under the maneuver-table reader: RFC 4180 records with the position of
// every field, plus the comment lines, so that an editor can rewrite a file keeping its
// comments and column order. It knows nothing about columns or numbers.
//
// Dialect: comma-separated; fields may be quoted with "" as the escaped quote; line
// breaks are LF, CRLF or a lone CR, mixed freely; a UTF-8 byte-order mark at the very
// start is skipped; blank lines (only spaces/tabs) are ignored; a line whose first
// non-blank character is '#' at the start of a record is a comment, and so is a line that is
// one quoted field starting with "#!" followed only by empty fields (a setting line that a
// spreadsheet quoted because it holds a comma: "#! origin_lon_deg = 7,25",,,). Spaces and tabs
// around a quoted field are allowed and dropped; in an unquoted field they are kept.
//
// Positions are 1-based. A column counts characters (UTF-8 code points), not bytes.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gyropanel::csv {

struct Position {
  int line = 1;
  int column = 1;
};

struct Field {
  std::string text;  // unescaped; an unquoted field keeps its surrounding spaces
  Position start;    // the field's first character (its opening quote if quoted)
  bool quoted = false;
};

struct Record {
  std::vector<Field> fields;  // never empty
  int line = 0;               // line of the first field
};

struct Comment {
  int line = 0;
  std::string text;  // the whole line, without its line break
};

// A malformed spot; parsing goes on after it so that later problems are found too.
struct Problem {
  Position at;
  std::string message;
};

struct Document {
  bool has_bom = false;         // the text started with EF BB BF
  bool crlf = false;            // the first line break was CR LF (for writing back alike)
  std::vector<Record> records;  // blank lines and comments are not records
  std::vector<Comment> comments;
  std::vector<Problem> problems;  // in text order; at most kMaxProblems are kept
  int problem_count = 0;          // all problems, including those not kept
};

inline constexpr int kMaxProblems = 1000;

// Linear in the text size; never throws except std::bad_alloc.
Document parse(std::string_view text);

// The field as it must be written so that parse() reads back `text`: quoted when it holds
// a comma, quote, CR, LF, starts with '#' or has spaces/tabs at either end. An empty field
// alone on its line must be written as "" by the caller (an empty line is a blank line).
std::string escape_field(std::string_view text);

// Where byte `offset` of `text` is, counted the way parse() counts (BOM skipped).
Position position_of(std::string_view text, std::size_t offset);

// position_of of each offset, in one pass over the text; the offsets must be ascending.
std::vector<Position> positions_of(std::string_view text, const std::vector<std::size_t>& offsets);

}  // namespace gyropanel::csv
