// How a column writes a number: the digits of the printf formats the outputs had, kept.
#include "gyropanel/interop/sample_columns.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gyropanel/model/number_text.hpp"

namespace gyropanel::interop {

void append_number(std::string& out, ColumnFormat format, int decimals, double value) {
  char buf[512];  // %.6f of the largest double is about 320 characters
  int n = 0;
  switch (format) {
    case ColumnFormat::Fixed: n = std::snprintf(buf, sizeof buf, "%.*f", decimals, value); break;
    case ColumnFormat::Integer: n = std::snprintf(buf, sizeof buf, "%lld", (long long)std::llround(value)); break;
    case ColumnFormat::Trimmed: out += number_text(value, decimals); return;
    case ColumnFormat::Text: return;
  }
  if (n > 0) out.append(buf, std::size_t(std::min(n, int(sizeof buf) - 1)));
}

}  // namespace gyropanel::interop
