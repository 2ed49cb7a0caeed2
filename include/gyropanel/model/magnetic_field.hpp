#pragma once
// The Earth's main magnetic field from a spherical-harmonic model with linear secular
// variation, in NOAA's WMM.COF text format. The World Magnetic Model 2025 (NOAA NCEI and BGS,
// epoch 2025.0, valid 2025.0 - 2030.0; assets/magnetic/README.md) is compiled in. The sums are
// GeographicLib's (SphericalHarmonic1, Schmidt semi-normalised, reference radius 6371.2 km),
// at the geocentric point of the WGS84 geodetic position; the field is turned into the local
// north, east, down frame there.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/model/diagnostic.hpp"

namespace gyropanel {

struct MagneticElements {
  double declination_deg = 0.0;  // variation, east +
  double inclination_deg = 0.0;  // dip, down +
  double north_nT = 0.0, east_nT = 0.0, down_nT = 0.0;
};

class MagneticModel {
 public:
  // WMM.COF text: a header "EPOCH NAME RELEASE-DATE", then one line "n m g h g_dot h_dot" per
  // coefficient (nT, nT per year), ended by a line of 9s. Nothing (and diagnostics at
  // FILE:LINE:COL) when the text is not one.
  static std::optional<MagneticModel> parse(std::string_view text, const std::string& file,
                                            std::vector<Diagnostic>& diagnostics);
  // At geodetic latitude and longitude (deg, WGS84), height above the ellipsoid (m; mean sea
  // level differs from it by less than 110 m, 0.001 deg of dip or less) and a decimal year.
  MagneticElements at(double lat_deg, double lon_deg, double height_m, double year) const;

  double epoch_year() const;
  int degree() const;
  const std::string& name() const;  // "WMM-2025"

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

// The bundled World Magnetic Model 2025.
const MagneticModel& wmm2025();

// The date the field is taken at when a flight has no start_time_utc: 2026-07-01T00:00:00Z,
// inside WMM2025's validity.
inline constexpr std::int64_t kDefaultMagneticDateUnixMs = 1782864000000;

// A UTC time as a decimal year: 2026-07-02T12:00:00Z is 2026 + 182.5 / 365.
double decimal_year(std::int64_t unix_ms);
// The date the field is taken at for a flight starting at `start_unix_ms`: the default date
// without one, and inside the model's validity (2025.0 to 2030.0) always. A track recorded in
// 2014 is flown with the field of 2025.0: the secular variation is a five-year straight line,
// and running it back a decade would be further off than the field of its first valid year.
double magnetic_year(std::optional<std::int64_t> start_unix_ms);
inline constexpr double kMagneticModelFirstYear = 2025.0;
inline constexpr double kMagneticModelLastYear = 2030.0;

}  // namespace gyropanel
