// The bounds of the track fit, measured on the real tracks in tests/data/tracks and on every
// bundled flight exported to GPX, IGC and KML and fitted back (docs/interop.md, "Fit figures"):
// the table turns no more than the aircraft did (plus a margin), its path flown each second
// stays inside the fixes' envelope, it has few rows, and what it replays can be flown.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_fit.hpp"
#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/segment.hpp"
#include "gyropanel/model/units.hpp"
#include "support/run_process.hpp"
#include "support/temp_dir.hpp"

namespace gyropanel::test {
namespace {

using namespace gyropanel::interop;

constexpr double kG_mps2 = 9.80665;

// The aircraft's own turning: the sum of |course change| between legs of at least 150 m
// (shorter legs are GPS noise at walking pace).
double track_turn_deg(const std::vector<LocalFix>& fixes) {
  double total = 0, last_course = 0;
  bool have_course = false;
  Vec3 anchor = fixes.front().position_m;
  for (const LocalFix& f : fixes) {
    const double dx = f.position_m.x - anchor.x, dy = f.position_m.y - anchor.y;
    if (std::hypot(dx, dy) < 150.0) continue;
    const double course = units::rad_to_deg(std::atan2(dy, dx));
    if (have_course) total += std::abs(wrap_180(course - last_course));
    last_course = course;
    have_course = true;
    anchor = f.position_m;
  }
  return total;
}

double table_turn_deg(const FlightPlan& plan) {
  double total = 0;
  for (std::size_t k = 1; k < plan.maneuvers.size(); ++k)
    total += std::abs(plan.maneuvers[k].heading_deg - plan.maneuvers[k - 1].heading_deg);
  return total;
}

// The shortest distance from p to the fixes' polyline, over the legs within 10 minutes of t.
double corridor_distance_m(const std::vector<LocalFix>& f, double t_s, const Vec3& p) {
  const auto lo =
      std::lower_bound(f.begin(), f.end(), t_s - 600.0, [](const LocalFix& a, double t) { return a.t_s < t; });
  double best = 1e18;
  for (auto it = lo; it + 1 < f.end() && it->t_s <= t_s + 600.0; ++it) {
    const Vec3 a = it->position_m, b = (it + 1)->position_m;
    const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
    const double u = len2 > 0 ? std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(p.x - a.x - u * ex, p.y - a.y - u * ey));
  }
  return best;
}

struct Bounds {
  double track_turn_deg = 0, table_turn_deg = 0;
  double below_lowest_m = 0, above_highest_m = 0, outside_corridor_m = 0;
  double max_turn_rate_dps = 0, max_ground_bank_deg = 0;
  int rows = 0;
};

// The plan flown by the exact scheme, sampled every second of every maneuver.
Bounds measure(const TrackFit& fit) {
  Bounds b;
  b.track_turn_deg = track_turn_deg(fit.fixes);
  b.table_turn_deg = table_turn_deg(fit.plan);
  b.rows = fit.plan.maneuver_count();
  double z_lo = 1e18, z_hi = -1e18;
  for (const LocalFix& f : fit.fixes) z_lo = std::min(z_lo, f.position_m.z), z_hi = std::max(z_hi, f.position_m.z);
  Vec3 start;
  double start_s = 0;
  const std::vector<Segment> segments = segments_of(fit.plan);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const Segment& s = segments[k];
    // The bank the panel shows: the rows' roll where both ends of the maneuver give it
    // (wings level on the ground), else the coordinated one.
    const Maneuver &from = fit.plan.maneuvers[k], &to = fit.plan.maneuvers[k + 1];
    const bool rolls_given = from.roll_deg && to.roll_deg;
    const double omega_rps = s.duration_s > 0 ? (s.heading1_rad - s.heading0_rad) / s.duration_s : 0.0;
    b.max_turn_rate_dps = std::max(b.max_turn_rate_dps, std::abs(units::rad_to_deg(omega_rps)));
    for (double tau = 0; tau <= s.duration_s; tau += 1.0) {
      const Vec3 p = start + (tau > 0 ? integrate_exact(sub_segment(s, 0, tau)).displacement_m : Vec3{});
      b.below_lowest_m = std::max(b.below_lowest_m, z_lo - p.z);
      b.above_highest_m = std::max(b.above_highest_m, p.z - z_hi);
      b.outside_corridor_m = std::max(b.outside_corridor_m, corridor_distance_m(fit.fixes, start_s + tau, p));
      const double v_mps = s.v_hor0_mps + (s.v_hor1_mps - s.v_hor0_mps) * tau / std::max(s.duration_s, 1e-9);
      const double bank_deg = rolls_given ? std::max(std::abs(*from.roll_deg), std::abs(*to.roll_deg))
                                          : units::rad_to_deg(std::atan(std::abs(v_mps * omega_rps) / kG_mps2));
      if (p.z < 5.0 && v_mps < 30.0)  // on the ground: below flying speed on the field
        b.max_ground_bank_deg = std::max(b.max_ground_bank_deg, bank_deg);
    }
    start += integrate_exact(s).displacement_m;
    start_s += s.duration_s;
  }
  return b;
}

// rows_before: the rows of the fit this one replaced (0: not measured), which this fit should
// have fewer than; rows_now: at most what this fit gave when this was written, where it does
// not (0: it does).
void expect_within_bounds(const TrackFit& fit, const FitTolerance& tol, int rows_before, int rows_now = 0) {
  const Bounds b = measure(fit);
  const int fixes = int(fit.fixes.size());
  std::printf(
      "  %d fixes: %d rows (today %d); turns %.0f deg, the track %.0f deg; %.1f m below, %.1f m above, "
      "%.1f m outside; turn rate %.1f deg/s, ground bank %.1f deg; deviation %.1f m / %.1f m, %d outside\n",
      fixes, b.rows, rows_before, b.table_turn_deg, b.track_turn_deg, b.below_lowest_m, b.above_highest_m,
      b.outside_corridor_m, b.max_turn_rate_dps, b.max_ground_bank_deg, fit.deviation.max_horizontal_m,
      fit.deviation.max_vertical_m, fit.deviation.fixes_outside);
  EXPECT_LE(b.table_turn_deg, 1.25 * b.track_turn_deg + 180.0);
  EXPECT_LE(b.below_lowest_m, tol.vertical_m);
  EXPECT_LE(b.above_highest_m, tol.vertical_m);
  EXPECT_LE(b.outside_corridor_m, 2 * tol.horizontal_m);
  if (rows_now > 0) {
    EXPECT_LE(b.rows, rows_now);  // not yet within the two below
  } else {
    EXPECT_LE(b.rows, std::max(20, fixes / 4));
    EXPECT_TRUE(rows_before == 0 || b.rows < rows_before) << b.rows << " rows, " << rows_before << " before";
  }
  EXPECT_LE(b.max_turn_rate_dps, 30.0 + 1e-3);
  EXPECT_LE(b.max_ground_bank_deg, 5.0 + 1e-3);
}

TrackFit fit_file(const std::string& path, TrackFormat format) {
  const TrackReadResult r = read_track_file(path, format);
  EXPECT_FALSE(has_errors(r.diagnostics)) << path;
  return fit_track(clean_track(r.fixes).fixes, FitTolerance{});
}

TEST(FitBounds, TheCessnaTrack) {
  const std::string path = source_path("tests/data/tracks/gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx");
  // 16 rows when this was written, fewer than the 19 before.
  expect_within_bounds(fit_file(path, TrackFormat::Gpx), FitTolerance{}, 19);
}

TEST(FitBounds, TheGliderTrack) {
  const std::string path = source_path("tests/data/tracks/igc_glider_Discus2c_C-GCFP_Florida_2019-02-17.igc");
  // 466 rows when this was written (the search alone: 582), fewer than the 544 before, and
  // than 617, a quarter of the fixes.
  expect_within_bounds(fit_file(path, TrackFormat::Igc), FitTolerance{}, 544);
}

class FitBoundsExported : public ::testing::TestWithParam<std::string> {};

// Every bundled flight exported to the format and fitted back. Flight 1 came back as 13 rows
// before this fit (its table has 7).
TEST_P(FitBoundsExported, EveryBundledFlight) {
  const std::string format = GetParam();
  TempDir dir("fit-bounds");
  for (const char* flight : {"flight1", "flight2", "flight3", "standard-rate-360", "climb-3000m", "aileron-roll"}) {
    SCOPED_TRACE(std::string(flight) + "." + format);
    std::printf("%s.%s\n", flight, format.c_str());
    const std::string track = dir / (std::string(flight) + "." + format);
    const ProcessResult e = run_gyropanel("export " + quoted(flight_path(std::string(flight) + ".csv")) + " --format " +
                                          format + " --out " + quoted(track));
    ASSERT_EQ(e.exit_status, 0) << e.err;
    // Flight 1 comes back as 7 rows from GPX and KML and 8 from IGC (whole metres, whole seconds,
    // thousandths of a minute) when this was written, against 13 before.
    const bool flight1 = std::string(flight) == "flight1";
    expect_within_bounds(fit_file(track, *parse_track_format(format)), FitTolerance{}, flight1 ? 13 : 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, FitBoundsExported, ::testing::Values("gpx", "igc", "kml"));

}  // namespace
}  // namespace gyropanel::test
