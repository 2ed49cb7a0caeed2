#pragma once
// Small formatting helpers shared by the commands.
#include <cstdio>
#include <string>
#include <string_view>

namespace gyropanel::cli {

std::string json_string(std::string_view text);  // quoted and escaped
std::string json_number(double value);           // number_text (model/number_text.hpp); null if not finite
std::string clock_text(double t_s);              // "MM:SS.s" or "H:MM:SS"

}  // namespace gyropanel::cli
