#include "gyropanel/cli/output.hpp"

#include <cmath>
#include <cstdio>

#include "gyropanel/model/number_text.hpp"

namespace gyropanel::cli {

std::string clock_text(double t_s) {
  const long long tenths = std::llround(t_s * 10.0);
  const long long s = tenths / 10, h = s / 3600, m = (s / 60) % 60;
  char buf[32];
  if (h > 0)
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", h, m, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%02lld:%02lld.%lld", m, s % 60, tenths % 10);
  return buf;
}

void print_diagnostics(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& d : diagnostics) std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
}

}  // namespace gyropanel::cli
