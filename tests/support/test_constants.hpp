#pragma once
// Published constants the tests' oracles are written with, and the one-line formulas built on
// them, written out here rather than taken from src/ so that a wrong constant there cannot
// agree with itself. One copy for every test file: the test files of a program are compiled
// together in unity batches (docs/build.md), where two files' own copies would clash.
#include <cmath>

namespace gyropanel::test {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kG = 9.80665;  // standard gravity, m/s² (the ISA's g0)
// The ISA's sea level and troposphere (ICAO Doc 7488, ISO 2533).
inline constexpr double kR = 287.05287;       // specific gas constant of dry air, J/(kg K)
inline constexpr double kGamma = 1.4;         // ratio of the specific heats of air
inline constexpr double kT0 = 288.15;         // K
inline constexpr double kP0 = 101325.0;       // Pa
inline constexpr double kRho0 = 1.225;        // kg/m³
inline constexpr double kL = 0.0065;          // temperature lapse rate, K/m
inline constexpr double kEarthR = 6356766.0;  // the Earth's radius for geopotential height, m
// Exact by definition: metres in a foot, metres per second in a knot.
inline constexpr double kFt = 0.3048;
inline constexpr double kKt = 1852.0 / 3600.0;

inline double rad(double d) { return d * kPi / 180.0; }
inline double deg(double r) { return r * 180.0 / kPi; }
inline double wrap360(double d) { return d - 360.0 * std::floor(d / 360.0); }
inline double wrap180(double d) { return d - 360.0 * std::floor((d + 180.0) / 360.0); }
// The geopotential height of a geometric height z (m), on the ISA's Earth radius.
inline double geopotential(double z) { return kEarthR * z / (kEarthR + z); }

}  // namespace gyropanel::test
