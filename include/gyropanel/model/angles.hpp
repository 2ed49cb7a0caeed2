#pragma once
// The one pair of angle wraps, in degrees.

namespace gyropanel {

// [0, 360): exact (fmod), never 360 for a tiny negative angle, never -0.
double wrap_360(double deg);
// [-180, 180).
double wrap_180(double deg);

}  // namespace gyropanel
