#pragma once
// One table of columns per output, shared by every line of it: trace's CSV, the CSV export and
// the ACMI properties each list {name, unit, format, getter} once, and the header and every
// row are written from that same list, so a header cannot fall out of step with its rows and a
// new column is one line.
#include <initializer_list>
#include <span>
#include <string>

namespace gyropanel::interop {

enum class ColumnFormat {
  Fixed,    // printf's %.Nf: N decimals, always written
  Trimmed,  // number_text(v, N): at most N decimals, trailing zeros dropped, never -0
  Integer,  // a whole number, %lld
  Text,     // the column's text getter
};

template <class Sample>
struct Column {
  const char* name;
  const char* unit;  // "" when the value has none (the name carries it where a file needs it)
  ColumnFormat format;
  int decimals;
  double (*value)(const Sample&);
  std::string (*text)(const Sample&) = nullptr;  // for ColumnFormat::Text only
};

// One value as a column writes it (not Text).
void append_number(std::string& out, ColumnFormat format, int decimals, double value);

template <class Sample>
void append_cell(std::string& out, const Column<Sample>& column, const Sample& sample) {
  if (column.format == ColumnFormat::Text) {
    out += column.text(sample);
  } else {
    append_number(out, column.format, column.decimals, column.value(sample));
  }
}

// The names of the tables' columns, in order, each followed by `separator` but the last.
template <class Sample>
std::string column_header(std::initializer_list<std::span<const Column<Sample>>> tables, char separator = ',') {
  std::string out;
  for (const auto& table : tables)
    for (const Column<Sample>& c : table) {
      if (!out.empty()) out += separator;
      out += c.name;
    }
  return out;
}

// One sample's cells for the same tables, in the same order.
template <class Sample>
std::string column_row(std::initializer_list<std::span<const Column<Sample>>> tables, const Sample& sample,
                       char separator = ',') {
  std::string out;
  bool first = true;
  for (const auto& table : tables)
    for (const Column<Sample>& c : table) {
      if (!first) out += separator;
      first = false;
      append_cell(out, c, sample);
    }
  return out;
}

}  // namespace gyropanel::interop
