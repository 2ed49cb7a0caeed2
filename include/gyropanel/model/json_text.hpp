#pragma once
// JSON text for what the program prints and saves: a string quoted and escaped, a number as
// number_text writes it (null when it is not finite: JSON has no NaN or infinity).
#include <string>
#include <string_view>

namespace gyropanel {

std::string json_string(std::string_view text);
std::string json_number(double value);

}  // namespace gyropanel
