#pragma once
// Vincenty's direct and inverse formulae on WGS84 (T. Vincenty, Survey Review 23(176), 1975):
// an oracle for the exports' positions that shares nothing with GeographicLib's azimuthal
// equidistant projection. For a local point x north, y east the expected position is the
// direct solution from the origin at azimuth atan2(y, x) over the distance hypot(x, y).
#include <cmath>

namespace gyropanel::test {

struct LatLon {
  double lat_deg = 0.0, lon_deg = 0.0;
};

namespace wgs84 {
inline constexpr double kA_m = 6378137.0;
inline constexpr double kF = 1 / 298.257223563;
inline constexpr double kB_m = kA_m * (1 - kF);
inline constexpr double kDegToRad = M_PI / 180.0;
}  // namespace wgs84

inline LatLon vincenty_direct(double lat1_deg, double lon1_deg, double azimuth_deg, double distance_m) {
  using namespace wgs84;
  if (distance_m == 0.0) return {lat1_deg, lon1_deg};
  const double a1 = azimuth_deg * kDegToRad;
  const double sa1 = std::sin(a1), ca1 = std::cos(a1);
  const double tanU1 = (1 - kF) * std::tan(lat1_deg * kDegToRad);
  const double cU1 = 1 / std::sqrt(1 + tanU1 * tanU1), sU1 = tanU1 * cU1;
  const double sigma1 = std::atan2(tanU1, ca1);
  const double sa = cU1 * sa1, cos2a = 1 - sa * sa;
  const double u2 = cos2a * (kA_m * kA_m - kB_m * kB_m) / (kB_m * kB_m);
  const double A = 1 + u2 / 16384 * (4096 + u2 * (-768 + u2 * (320 - 175 * u2)));
  const double B = u2 / 1024 * (256 + u2 * (-128 + u2 * (74 - 47 * u2)));
  double sigma = distance_m / (kB_m * A), prev = 0, c2sm = 0, ss = 0, cs = 0;
  for (int i = 0; i < 200; ++i) {
    c2sm = std::cos(2 * sigma1 + sigma);
    ss = std::sin(sigma);
    cs = std::cos(sigma);
    const double ds =
        B * ss *
        (c2sm + B / 4 * (cs * (-1 + 2 * c2sm * c2sm) - B / 6 * c2sm * (-3 + 4 * ss * ss) * (-3 + 4 * c2sm * c2sm)));
    prev = sigma;
    sigma = distance_m / (kB_m * A) + ds;
    if (std::fabs(sigma - prev) < 1e-14) break;
  }
  c2sm = std::cos(2 * sigma1 + sigma);
  ss = std::sin(sigma);
  cs = std::cos(sigma);
  const double x = sU1 * ss - cU1 * cs * ca1;
  const double lat2 = std::atan2(sU1 * cs + cU1 * ss * ca1, (1 - kF) * std::sqrt(sa * sa + x * x));
  const double lambda = std::atan2(ss * sa1, cU1 * cs - sU1 * ss * ca1);
  const double C = kF / 16 * cos2a * (4 + kF * (4 - 3 * cos2a));
  const double L = lambda - (1 - C) * kF * sa * (sigma + C * ss * (c2sm + C * cs * (-1 + 2 * c2sm * c2sm)));
  double lon2 = lon1_deg + L / kDegToRad;
  if (lon2 >= 180) lon2 -= 360;
  if (lon2 < -180) lon2 += 360;
  return {lat2 / kDegToRad, lon2};
}

inline LatLon expected_position(double origin_lat_deg, double origin_lon_deg, double x_north_m, double y_east_m) {
  return vincenty_direct(origin_lat_deg, origin_lon_deg, std::atan2(y_east_m, x_north_m) / wgs84::kDegToRad,
                         std::hypot(x_north_m, y_east_m));
}

// The distance between two nearby points, metres (a local flat approximation on the
// ellipsoid's radii of curvature: exact enough below a kilometre, which is what a check
// of a position's error needs).
inline double nearby_distance_m(const LatLon& p, const LatLon& q) {
  using namespace wgs84;
  const double e2 = kF * (2 - kF);
  const double lat = p.lat_deg * kDegToRad, s = std::sin(lat);
  const double w = std::sqrt(1 - e2 * s * s);
  const double meridian_m = kA_m * (1 - e2) / (w * w * w), normal_m = kA_m / w;
  double dlon = q.lon_deg - p.lon_deg;
  if (dlon > 180) dlon -= 360;
  if (dlon < -180) dlon += 360;
  return std::hypot((q.lat_deg - p.lat_deg) * kDegToRad * meridian_m, dlon * kDegToRad * normal_m * std::cos(lat));
}

}  // namespace gyropanel::test
