// The local frame against GeographicLib's geodesic (distance and azimuth) and round trips.
#include "gyropanel/interop/local_frame.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace gyropanel::interop {
namespace {

// Vincenty's inverse formula on WGS84: an oracle independent of GeographicLib.
void vincenty_inverse(double lat1, double lon1, double lat2, double lon2, double& s, double& azi1) {
  const double a = 6378137.0, f = 1 / 298.257223563, b = a * (1 - f);
  const double d2r = M_PI / 180;
  const double L = (lon2 - lon1) * d2r;
  const double U1 = std::atan((1 - f) * std::tan(lat1 * d2r)), U2 = std::atan((1 - f) * std::tan(lat2 * d2r));
  const double sU1 = std::sin(U1), cU1 = std::cos(U1), sU2 = std::sin(U2), cU2 = std::cos(U2);
  double lambda = L, prev = 0, sS = 0, cS = 0, sig = 0, ca2 = 0, c2m = 0;
  for (int i = 0; i < 200; ++i) {
    const double sl = std::sin(lambda), cl = std::cos(lambda);
    sS = std::hypot(cU2 * sl, cU1 * sU2 - sU1 * cU2 * cl);
    cS = sU1 * sU2 + cU1 * cU2 * cl;
    sig = std::atan2(sS, cS);
    const double sa = cU1 * cU2 * sl / sS;
    ca2 = 1 - sa * sa;
    c2m = ca2 != 0 ? cS - 2 * sU1 * sU2 / ca2 : 0;
    const double C = f / 16 * ca2 * (4 + f * (4 - 3 * ca2));
    prev = lambda;
    lambda = L + (1 - C) * f * sa * (sig + C * sS * (c2m + C * cS * (-1 + 2 * c2m * c2m)));
    if (std::fabs(lambda - prev) < 1e-13) break;
  }
  const double u2 = ca2 * (a * a - b * b) / (b * b);
  const double A = 1 + u2 / 16384 * (4096 + u2 * (-768 + u2 * (320 - 175 * u2)));
  const double B = u2 / 1024 * (256 + u2 * (-128 + u2 * (74 - 47 * u2)));
  const double dS =
      B * sS * (c2m + B / 4 * (cS * (-1 + 2 * c2m * c2m) - B / 6 * c2m * (-3 + 4 * sS * sS) * (-3 + 4 * c2m * c2m)));
  s = b * A * (sig - dS);
  azi1 = std::atan2(cU2 * std::sin(lambda), cU1 * sU2 - sU1 * cU2 * std::cos(lambda)) / d2r;
}

TEST(LocalFrame, DistanceAndAzimuthFromTheOriginAreTheLocalPolarCoordinates) {
  const LocalFrame frame(47.26, 11.35);
  for (double x : {-40000.0, -1500.0, 0.0, 2500.0, 60000.0})
    for (double y : {-30000.0, 0.0, 700.0, 45000.0}) {
      if (x == 0 && y == 0) continue;
      const GeoPoint p = frame.to_geo(x, y);
      double s = 0, azi = 0;
      vincenty_inverse(47.26, 11.35, p.lat_deg, p.lon_deg, s, azi);
      EXPECT_NEAR(s, std::hypot(x, y), 1e-3) << x << "," << y;
      EXPECT_NEAR(azi, std::atan2(y, x) * 180 / M_PI, 1e-7) << x << "," << y;
    }
}

TEST(LocalFrame, RoundTripsToASmallFractionOfAMillimetre) {
  for (double lat0 : {-33.9, 0.0, 28.5, 69.7}) {
    const LocalFrame frame(lat0, -81.2);
    for (double x : {-80000.0, 3.0, 120000.0})
      for (double y : {-5000.0, 0.5, 90000.0}) {
        const GeoPoint g = frame.to_geo(x, y);
        const LocalPoint l = frame.to_local(g.lat_deg, g.lon_deg);
        EXPECT_NEAR(l.x_north_m, x, 1e-6);
        EXPECT_NEAR(l.y_east_m, y, 1e-6);
      }
  }
}

TEST(LocalFrame, NorthIsPlusXAndEastIsPlusY) {
  const LocalFrame frame(10.0, 20.0);
  const GeoPoint north = frame.to_geo(1000.0, 0.0);
  const GeoPoint east = frame.to_geo(0.0, 1000.0);
  EXPECT_GT(north.lat_deg, 10.0);
  EXPECT_NEAR(north.lon_deg, 20.0, 1e-12);
  EXPECT_GT(east.lon_deg, 20.0);
  EXPECT_NEAR(east.lat_deg, 10.0, 1e-4);
}

}  // namespace
}  // namespace gyropanel::interop
