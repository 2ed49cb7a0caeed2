#pragma once
// A problem found in an input file, located precisely enough for an editor to jump to it.
#include <string>
#include <vector>

namespace gyropanel {

enum class Severity { Error, Warning };

struct Diagnostic {
  std::string file;  // as the user named it
  int line = 0;      // 1-based; 0 when the problem concerns the whole file
  int column = 0;    // 1-based; 0 when unknown
  Severity severity = Severity::Error;
  std::string message;
};

// "FILE:LINE:COL: error: message" (LINE/COL omitted when 0), the form compilers use.
std::string format_diagnostic(const Diagnostic& d);

bool has_errors(const std::vector<Diagnostic>& diagnostics);

}  // namespace gyropanel
