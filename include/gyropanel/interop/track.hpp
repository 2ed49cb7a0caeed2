#pragma once
// A recorded flight track (GPX, IGC, KML, Tacview ACMI, or CSV with positions) as timed WGS84
// fixes, read with the line of every fix so that problems can be reported FILE:LINE.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/model/diagnostic.hpp"

namespace gyropanel::interop {

enum class TrackFormat { Gpx, Igc, Kml, Acmi, Csv };

const char* track_format_name(TrackFormat format);  // "gpx", "igc", "kml", "acmi", "csv"
std::optional<TrackFormat> parse_track_format(std::string_view name);
// From the file's extension, case-insensitively (".gpx", ".igc", ".kml", ".acmi", ".txt.acmi", ".csv").
std::optional<TrackFormat> track_format_of_path(std::string_view path);
// What a file's first bytes say it is, whatever its name: GPX or KML (an XML prologue, then a
// <gpx> or <kml> root element), IGC (an A record, then H records), Tacview ACMI (its
// `FileType=text/acmi/tacview` line) or a CSV of fixes (a header naming a latitude and a
// longitude column and no maneuver table's v_hor_kmh). nullopt for anything else, a maneuver
// table among them.
std::optional<TrackFormat> sniff_track_format(std::string_view head);
// The bytes sniff_track_format looks at: the start of a file is enough.
inline constexpr std::size_t kTrackSniffBytes = 4096;
// A file's track format by its content (its first kTrackSniffBytes), else by its name; a .csv
// is a track only when its header names positions (a maneuver table is not a track), and a
// file that cannot be read goes by its name. nullopt: not a track.
std::optional<TrackFormat> track_format_of_file(const std::string& path);
// True when a CSV header's column names (as the header has them) are a track's: a latitude
// and a longitude column (the names read_track_csv takes) and no v_hor_kmh.
bool csv_header_names_fixes(const std::vector<std::string>& names);

struct Fix {
  std::int64_t time_unix_ms = 0;  // UTC
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double altitude_msl_m = 0.0;
  int line = 0;  // where the fix is in the file, 1-based
};

struct TrackReadResult {
  std::vector<Fix> fixes;               // in file order, not yet cleaned (clean_track)
  std::vector<Diagnostic> diagnostics;  // errors stop the import
  std::string altitude_source;          // what the altitudes are, for the report ("GNSS altitude")
  int no_gps_fix = 0;                   // fixes left out: the recorder had no GPS fix (IGC validity V)
  std::string aircraft;                 // what the file says of the aircraft and pilot ("Discus 2c CGCFP, pilot ...")
};

// Which of an IGC file's two altitudes the fixes take (other formats have one).
enum class AltitudeChoice {
  Auto,      // GNSS where the recorder wrote it, else pressure
  Gnss,      // the GNSS altitude (an error if the recorder wrote none)
  Pressure,  // the pressure altitude, moved to the GNSS altitude at the first valid fix that has one
};
const char* altitude_choice_name(AltitudeChoice choice);  // "auto", "gnss", "pressure"
std::optional<AltitudeChoice> parse_altitude_choice(std::string_view name);

struct TrackReadOptions {
  AltitudeChoice altitude = AltitudeChoice::Auto;
};

// Bigger files are refused (100 000 GPX track points are about 10 MB).
inline constexpr std::size_t kMaxTrackFileBytes = std::size_t(256) << 20;

// Parses a track already in memory; file_name is used in the diagnostics only. A track with
// fewer than two fixes is an error.
TrackReadResult read_track_text(std::string_view text, TrackFormat format, const std::string& file_name,
                                const TrackReadOptions& options = {});
// Reads and parses a file; an unreadable file is an error diagnostic, never an exception.
TrackReadResult read_track_file(const std::string& path, TrackFormat format, const TrackReadOptions& options = {});

// The readers, one per format (src/interop/*_reader.cpp). They report the problems they find
// but not "too few fixes", which read_track_text adds.
TrackReadResult read_gpx(std::string_view text, const std::string& file_name);
TrackReadResult read_kml(std::string_view text, const std::string& file_name);
TrackReadResult read_igc(std::string_view text, const std::string& file_name, const TrackReadOptions& options = {});
TrackReadResult read_acmi(std::string_view text, const std::string& file_name);
TrackReadResult read_track_csv(std::string_view text, const std::string& file_name);

// ISO 8601 date and time as GPX, KML and ACMI write it: YYYY-MM-DDTHH:MM:SS[.fff][Z|+HH:MM|-HH:MM]
// (no zone means UTC), rounded to the millisecond.
std::optional<std::int64_t> parse_iso_time_ms(std::string_view text);

// What clean_track dropped, by reason.
struct DroppedFixes {
  int no_gps_fix = 0;        // the recorder had no GPS fix (IGC validity V), left out by the reader
  int duplicates = 0;        // the same time as the fix before
  int time_backwards = 0;    // earlier than the fix before
  int impossible_jumps = 0;  // a spike faster than kMaxTrackSpeedMps there and back
  int total() const { return no_gps_fix + duplicates + time_backwards + impossible_jumps; }
};

// Faster than any aircraft a trainee replays, and than any recorder's honest fix (m/s).
inline constexpr double kMaxTrackSpeedMps = 350.0;

struct CleanTrack {
  std::vector<Fix> fixes;  // strictly increasing in time
  DroppedFixes dropped;
};
CleanTrack clean_track(std::vector<Fix> fixes);

}  // namespace gyropanel::interop
