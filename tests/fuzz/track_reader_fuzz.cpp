// libFuzzer entry for the track readers and the fit: any bytes, read as the format the first
// byte names ('g' GPX, 'i' IGC, 'k' KML, 'a' ACMI, 'c' CSV; other bytes modulo 5), must give
// located diagnostics or at least two fixes in range, without a crash; a small clean track
// must fit to a table that reads back without errors.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_fit.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/model/table_writer.hpp"

namespace {

using namespace gyropanel;
using namespace gyropanel::interop;

void require(bool ok) {
  if (!ok) std::abort();  // libFuzzer saves the input that got here
}

TrackFormat format_of(unsigned char c) {
  switch (c) {
    case 'g': return TrackFormat::Gpx;
    case 'i': return TrackFormat::Igc;
    case 'k': return TrackFormat::Kml;
    case 'a': return TrackFormat::Acmi;
    case 'c': return TrackFormat::Csv;
  }
  static const TrackFormat all[] = {TrackFormat::Gpx, TrackFormat::Igc, TrackFormat::Kml, TrackFormat::Acmi,
                                    TrackFormat::Csv};
  return all[c % 5];
}

void check_fit(const std::vector<Fix>& fixes) {
  const CleanTrack clean = clean_track(fixes);
  for (std::size_t i = 1; i < clean.fixes.size(); ++i)
    require(clean.fixes[i].time_unix_ms > clean.fixes[i - 1].time_unix_ms);
  require(int(clean.fixes.size()) + clean.dropped.total() == int(fixes.size()));
  if (clean.fixes.size() < 2 || clean.fixes.size() > 200) return;
  const TrackFit fit = fit_track(clean.fixes, FitTolerance{});
  require(fit.plan.maneuvers.size() >= 2);
  const TableReadResult back = read_table_text(format_table_text(fit.plan, {"fuzz"}), "fuzz.csv");
  require(back.plan.has_value());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const TrackReadResult r = read_track_text(text, format_of(data[0]), "fuzz.trk");
  for (const Diagnostic& d : r.diagnostics) require(d.line >= 0 && d.column >= 0 && !d.message.empty());
  require(r.diagnostics.size() <= 40);
  if (has_errors(r.diagnostics)) return 0;
  require(r.fixes.size() >= 2);
  for (const Fix& f : r.fixes) {
    require(f.lat_deg >= -90 && f.lat_deg <= 90 && f.lon_deg >= -180 && f.lon_deg <= 180);
    require(std::isfinite(f.altitude_msl_m) && f.line >= 1);
  }
  check_fit(r.fixes);
  return 0;
}
