#pragma once
// The one way a number becomes text in what gyropanel writes (tables, settings, messages,
// JSON, exports): the shortest digits that read back as the same double, in plain decimals
// where that is not much longer (1000, not 1e+03), and never "-0".
#include <string>

namespace gyropanel {

// Shortest round trip; "nan", "inf" and "-inf" for the values that have no digits.
std::string number_text(double value);
// Rounded to at most max_decimals decimals, trailing zeros dropped ("12.5", "3", never "-0").
std::string number_text(double value, int max_decimals);
// Exactly `decimals` decimals (0 .. 12), for labels and read-outs that must not jump in width
// ("12.50", "3"), never "-0.0": the one formatter of the dials and the views.
std::string fixed_text(double value, int decimals);

}  // namespace gyropanel
