#pragma once
// Small formatting helpers shared by the commands.
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/model/json_text.hpp"

namespace gyropanel::cli {

using gyropanel::json_number;
using gyropanel::json_string;        // model/json_text.hpp
std::string clock_text(double t_s);  // "MM:SS.s" or "H:MM:SS"
// Each diagnostic on stderr, one a line (FILE:LINE:COL: ...).
void print_diagnostics(const std::vector<Diagnostic>& diagnostics);

}  // namespace gyropanel::cli
