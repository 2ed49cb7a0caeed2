#pragma once
// Small formatting helpers shared by the commands.
#include <cstdio>
#include <string>
#include <string_view>

#include "gyropanel/model/json_text.hpp"

namespace gyropanel::cli {

using gyropanel::json_number;
using gyropanel::json_string;        // model/json_text.hpp
std::string clock_text(double t_s);  // "MM:SS.s" or "H:MM:SS"

}  // namespace gyropanel::cli
