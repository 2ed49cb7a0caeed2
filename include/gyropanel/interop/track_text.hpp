#pragma once
// Small text helpers the track readers share. A fix's text inside a message is written with
// the model's quoted() (text_util.hpp): escaped and cut like the table reader's.
#include <optional>
#include <string>
#include <string_view>

namespace gyropanel::interop {

// A decimal number (spaces around it allowed), finite; nothing otherwise.
std::optional<double> parse_number(std::string_view text);
// Latitude and longitude in range ([-90, 90] and [-180, 180]), or the message saying why not.
std::optional<std::string> check_lat_lon(double lat_deg, double lon_deg);
std::string_view trim_space(std::string_view s);  // spaces, tabs, CR and LF

}  // namespace gyropanel::interop
