#pragma once
// Unit conversions. Everything inside the core is SI (m, s, m/s, kg, K, Pa) with
// angles in degrees where the name says _deg; these helpers are used at the edges only.

namespace gyropanel::units {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kRadPerDeg = kPi / 180.0;

inline constexpr double kMetresPerFoot = 0.3048;
inline constexpr double kMetresPerNauticalMile = 1852.0;
inline constexpr double kSecondsPerMinute = 60.0;
inline constexpr double kSecondsPerHour = 3600.0;

constexpr double deg_to_rad(double deg) { return deg * kRadPerDeg; }
constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }

constexpr double kmh_to_mps(double kmh) { return kmh * 1000.0 / kSecondsPerHour; }
constexpr double mps_to_kmh(double mps) { return mps * kSecondsPerHour / 1000.0; }
constexpr double mps_to_kt(double mps) { return mps * kSecondsPerHour / kMetresPerNauticalMile; }
constexpr double kt_to_mps(double kt) { return kt * kMetresPerNauticalMile / kSecondsPerHour; }
constexpr double m_to_ft(double m) { return m / kMetresPerFoot; }
constexpr double ft_to_m(double ft) { return ft * kMetresPerFoot; }
constexpr double mps_to_fpm(double mps) { return m_to_ft(mps) * kSecondsPerMinute; }
constexpr double min_to_s(double min) { return min * kSecondsPerMinute; }
constexpr double kelvin_to_celsius(double k) { return k - 273.15; }
constexpr double pa_to_hpa(double pa) { return pa / 100.0; }

}  // namespace gyropanel::units
