// IGC (the FAI's flight recorder format): the date from the HFDTE record, the fixes from the
// B records, the aircraft and pilot from the H records. A B record whose validity byte is V
// (no 3-D GPS fix; its GNSS altitude is 0) is left out and counted. Altitudes are the GNSS ones
// by default; a recorder that writes none (all zero) gives its pressure altitude instead, and
// `--altitude pressure` takes the pressure altitude moved to the GNSS altitude at the first
// valid fix. The time of day rolls over at midnight UTC: a time more than 12 h before the last
// one is the next day.
#include <cstdint>
#include <iterator>
#include <optional>

#include "gyropanel/interop/reader_diagnostics.hpp"
#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_text.hpp"
#include "gyropanel/model/civil_time.hpp"
#include "gyropanel/model/text_util.hpp"

namespace gyropanel::interop {
namespace {

struct BRecord {
  int line = 0;
  int time_of_day_s = 0;
  double lat_deg = 0, lon_deg = 0;
  int pressure_alt_m = 0, gnss_alt_m = 0;
};

// The H records' names for what the table's first comment says of the flight.
struct HeaderField {
  std::string_view prefix;  // the record up to its colon, without the source letter (F, O, P)
  const char* label;        // "" for the glider's type, written first
};
constexpr HeaderField kHeaderFields[] = {
    {"GTYGLIDERTYPE:", ""}, {"GIDGLIDERID:", ""}, {"PLTPILOTINCHARGE:", "pilot "}, {"PLTPILOT:", "pilot "}};

// Five characters of altitude in metres, a leading '-' allowed.
bool read_altitude(std::string_view s, std::size_t at, int& value) {
  if (at + 5 > s.size()) return false;
  if (s[at] == '-') {
    if (!read_fixed_digits(s, at + 1, 4, value)) return false;
    value = -value;
    return true;
  }
  return read_fixed_digits(s, at, 5, value);
}

class IgcReader {
 public:
  IgcReader(std::string_view text, const std::string& file, const TrackReadOptions& options)
      : text_(text), issues_(file), options_(options) {}

  TrackReadResult read() {
    int line_number = 0;
    for (std::size_t at = 0; at < text_.size() && !issues_.full();) {
      const std::size_t end = std::min(text_.find('\n', at), text_.size());
      std::string_view line = text_.substr(at, end - at);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      ++line_number;
      if (line.substr(0, 5) == "HFDTE")
        date_record(line, line_number);
      else if (line.size() > 2 && line[0] == 'H')
        header_record(line.substr(2));
      else if (!line.empty() && line[0] == 'B')
        b_record(line, line_number);
      at = end + 1;
    }
    return finish();
  }

 private:
  void error(int line, int column, std::string message) { issues_.error(line, column, std::move(message)); }

  void date_record(std::string_view line, int number) {
    std::size_t at = 5;
    if (line.substr(at, 5) == "DATE:") at += 5;  // the 2016 form "HFDTEDATE:DDMMYY,NN"
    int day, month, year;
    if (!read_fixed_digits(line, at, 2, day) || !read_fixed_digits(line, at + 2, 2, month) ||
        !read_fixed_digits(line, at + 4, 2, year) || day < 1 || day > 31 || month < 1 || month > 12)
      return error(number, int(at) + 1, "HFDTE must give the date as DDMMYY, got " + quoted(line.substr(at)));
    year += year < 80 ? 2000 : 1900;
    date_days_ = days_from_civil(year, unsigned(month), unsigned(day));
  }

  // "HFGTYGLIDERTYPE:Discus 2c" and the like, the first of each kind (an empty value is none).
  void header_record(std::string_view rest) {
    for (std::size_t i = 0; i < std::size(kHeaderFields); ++i)
      if (rest.substr(0, kHeaderFields[i].prefix.size()) == kHeaderFields[i].prefix && header_[i].empty())
        header_[i] = std::string(trim(rest.substr(kHeaderFields[i].prefix.size())));
  }

  std::string aircraft_text() const {
    std::string out;
    for (std::size_t i = 0; i < std::size(kHeaderFields); ++i) {
      if (header_[i].empty() || (i == 3 && !header_[2].empty())) continue;  // one pilot line
      if (!out.empty()) out += i >= 2 ? ", " : " ";
      out += kHeaderFields[i].label;
      out += header_[i];
    }
    return out;
  }

  void b_record(std::string_view line, int number) {
    if (line.size() < 35)
      return error(number, 1, "B record is too short (" + std::to_string(line.size()) + " characters, needs 35)");
    BRecord b;
    b.line = number;
    int hh, mm, ss, lat_d, lat_m, lon_d, lon_m;
    if (!read_fixed_digits(line, 1, 2, hh) || !read_fixed_digits(line, 3, 2, mm) ||
        !read_fixed_digits(line, 5, 2, ss) || hh > 23 || mm > 59 || ss > 59)
      return error(number, 2, "B record time must be HHMMSS, got " + quoted(line.substr(1, 6)));
    if (!read_fixed_digits(line, 7, 2, lat_d) || !read_fixed_digits(line, 9, 5, lat_m) ||
        (line[14] != 'N' && line[14] != 'S'))
      return error(number, 8, "B record latitude must be DDMMmmm then N or S, got " + quoted(line.substr(7, 8)));
    if (!read_fixed_digits(line, 15, 3, lon_d) || !read_fixed_digits(line, 18, 5, lon_m) ||
        (line[23] != 'E' && line[23] != 'W'))
      return error(number, 16, "B record longitude must be DDDMMmmm then E or W, got " + quoted(line.substr(15, 9)));
    if (lat_m >= 60000 || lon_m >= 60000)
      return error(number, lat_m >= 60000 ? 10 : 19, "B record minutes must be below 60");
    if (!read_altitude(line, 25, b.pressure_alt_m))
      return error(number, 26, "B record pressure altitude must be 5 digits, got " + quoted(line.substr(25, 5)));
    if (!read_altitude(line, 30, b.gnss_alt_m))
      return error(number, 31, "B record GNSS altitude must be 5 digits, got " + quoted(line.substr(30, 5)));
    if (line[24] != 'A' && line[24] != 'V')
      return error(number, 25,
                   "B record validity must be A (3-D fix) or V (no GPS fix), got " + quoted(line.substr(24, 1)));
    if (line[24] == 'V') {  // no GPS fix: its position may be stale and its GNSS altitude is 0
      ++r_.no_gps_fix;
      return;
    }
    b.time_of_day_s = hh * 3600 + mm * 60 + ss;
    b.lat_deg = (lat_d + lat_m / 60000.0) * (line[14] == 'S' ? -1 : 1);
    b.lon_deg = (lon_d + lon_m / 60000.0) * (line[23] == 'W' ? -1 : 1);
    if (const auto why = check_lat_lon(b.lat_deg, b.lon_deg)) return error(number, 8, *why);
    records_.push_back(b);
  }

  // The altitude every fix takes, and what the report says it is.
  bool choose_altitude() {
    const BRecord* first_gnss = nullptr;
    for (const BRecord& b : records_)
      if (b.gnss_alt_m != 0 && !first_gnss) first_gnss = &b;
    const AltitudeChoice choice = options_.altitude;
    if (choice == AltitudeChoice::Gnss && !first_gnss && !records_.empty()) {
      error(records_.front().line, 31,
            "--altitude gnss: the recorder wrote no GNSS altitude (0 in every valid B record)");
      return false;
    }
    use_gnss_ = first_gnss && choice != AltitudeChoice::Pressure;
    if (use_gnss_) {
      r_.altitude_source = "GNSS altitude";
    } else if (first_gnss) {
      pressure_offset_m_ = first_gnss->gnss_alt_m - first_gnss->pressure_alt_m;
      r_.altitude_source = "pressure altitude, moved by " + std::to_string(pressure_offset_m_) +
                           " m to the GNSS altitude at line " + std::to_string(first_gnss->line);
    } else {
      r_.altitude_source = "pressure altitude (the recorder wrote no GNSS altitude)";
    }
    return true;
  }

  TrackReadResult finish() {
    r_.aircraft = aircraft_text();
    if (issues_.any()) return result();
    if (!records_.empty() && !date_days_)
      error(records_.front().line, 1, "B record before any HFDTE date record (the fixes' date is unknown)");
    if (!choose_altitude()) return result();
    std::int64_t day = date_days_.value_or(0);
    int last_s = -1;
    for (const BRecord& b : records_) {
      if (last_s >= 0 && b.time_of_day_s < last_s - 12 * 3600) ++day;  // past midnight
      last_s = b.time_of_day_s;
      const std::int64_t ms = (day * 86400 + b.time_of_day_s) * 1000;
      const double altitude_m = use_gnss_ ? b.gnss_alt_m : b.pressure_alt_m + pressure_offset_m_;
      r_.fixes.push_back(Fix{ms, b.lat_deg, b.lon_deg, altitude_m, b.line});
    }
    return result();
  }

  TrackReadResult result() {
    r_.diagnostics = issues_.take();
    return std::move(r_);
  }

  std::string_view text_;
  ReaderDiagnostics issues_;
  TrackReadOptions options_;
  std::string header_[std::size(kHeaderFields)];
  bool use_gnss_ = false;
  int pressure_offset_m_ = 0;
  std::optional<std::int64_t> date_days_;
  std::vector<BRecord> records_;
  TrackReadResult r_;
};

}  // namespace

TrackReadResult read_igc(std::string_view text, const std::string& file_name, const TrackReadOptions& options) {
  return IgcReader(text, file_name, options).read();
}

}  // namespace gyropanel::interop
