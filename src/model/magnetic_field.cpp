// The main field from WMM.COF coefficients, summed by GeographicLib (magnetic_field.hpp).
#include "gyropanel/model/magnetic_field.hpp"

#include <algorithm>

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/SphericalHarmonic1.hpp>
#include <charconv>
#include <cmath>

#include "gyropanel/model/civil_time.hpp"
#include "gyropanel/model/embedded.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {

namespace {

constexpr double kReferenceRadiusM = 6371200.0;  // the WMM's geomagnetic reference radius
constexpr int kMaxDegree = 20;

// GeographicLib's column-major layout: (n, m) at m N - m (m - 1) / 2 + n; S without m = 0.
std::size_t c_index(int n, int m, int degree) { return std::size_t(m * degree - m * (m - 1) / 2 + n); }
std::size_t s_index(int n, int m, int degree) { return c_index(n, m, degree) - std::size_t(degree + 1); }

// The whitespace-separated fields of a line, with their 1-based columns.
struct Field {
  std::string_view text;
  int column = 0;
};
std::vector<Field> fields_of(std::string_view line) {
  std::vector<Field> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t from = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > from) out.push_back({line.substr(from, i - from), int(from) + 1});
  }
  return out;
}

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t from = 0;
  while (from < text.size()) {
    std::size_t end = text.find('\n', from);
    if (end == std::string_view::npos) end = text.size();
    out.push_back(text.substr(from, end - from));
    from = end + 1;
  }
  return out;
}

bool number_of(std::string_view s, double& v) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(v);
}

struct Row {
  int n = 0, m = 0;
  double g = 0.0, h = 0.0, g_dot = 0.0, h_dot = 0.0;
};

}  // namespace

struct MagneticModel::Impl {
  std::string name;
  double epoch_year = 0.0;
  int degree = 0;
  std::vector<double> c, s, c_dot, s_dot;
  GeographicLib::SphericalHarmonic1 sum;  // points into the vectors above: built last

  Impl(std::string name_, double epoch, int n_max, const std::vector<Row>& rows)
      : name(std::move(name_)),
        epoch_year(epoch),
        degree(n_max),
        c(std::size_t((n_max + 1) * (n_max + 2) / 2), 0.0),
        s(std::size_t(n_max * (n_max + 1) / 2), 0.0),
        c_dot(c.size(), 0.0),
        s_dot(s.size(), 0.0) {
    for (const Row& r : rows) {
      c[c_index(r.n, r.m, degree)] = r.g;
      c_dot[c_index(r.n, r.m, degree)] = r.g_dot;
      if (r.m == 0) continue;
      s[s_index(r.n, r.m, degree)] = r.h;
      s_dot[s_index(r.n, r.m, degree)] = r.h_dot;
    }
    sum = GeographicLib::SphericalHarmonic1(c, s, degree, c_dot, s_dot, degree, kReferenceRadiusM,
                                            GeographicLib::SphericalHarmonic1::SCHMIDT);
  }
};

namespace {

// One coefficient line "n m g h g_dot h_dot"; false (and a diagnostic) when it is not one.
bool read_row(std::string_view line, int line_no, const std::string& file, Row& row, std::vector<Diagnostic>& out) {
  const std::vector<Field> f = fields_of(line);
  const auto fail = [&](int column, std::string why) {
    out.push_back({file, line_no, column, Severity::Error, std::move(why)});
    return false;
  };
  if (f.size() != 6) return fail(1, "expected 6 numbers: n m g h g_dot h_dot");
  double v[6];
  for (int i = 0; i < 6; ++i)
    if (!number_of(f[std::size_t(i)].text, v[i]))
      return fail(f[std::size_t(i)].column, "'" + std::string(f[std::size_t(i)].text) + "' is not a number");
  row = {int(v[0]), int(v[1]), v[2], v[3], v[4], v[5]};
  if (double(row.n) != v[0] || double(row.m) != v[1] || row.n < 1 || row.n > kMaxDegree || row.m < 0 || row.m > row.n)
    return fail(f[0].column, "degree and order must be whole numbers with 1 <= n <= 20 and 0 <= m <= n");
  return true;
}

}  // namespace

std::optional<MagneticModel> MagneticModel::parse(std::string_view text, const std::string& file,
                                                  std::vector<Diagnostic>& diagnostics) {
  const std::size_t errors_before = diagnostics.size();
  std::vector<Row> rows;
  double epoch = 0.0;
  std::string name;
  int line_no = 0, n_max = 0;
  bool ended = false;
  for (std::string_view line : lines_of(text)) {
    ++line_no;
    const std::vector<Field> f = fields_of(line);
    if (ended || f.empty()) continue;
    if (line_no == 1) {
      if (f.size() < 2 || !number_of(f[0].text, epoch))
        diagnostics.push_back({file, 1, 1, Severity::Error, "expected the header EPOCH NAME DATE"});
      else
        name = std::string(f[1].text);
      continue;
    }
    if (f[0].text.substr(0, 4) == "9999") {
      ended = true;
      continue;
    }
    Row row;
    if (!read_row(line, line_no, file, row, diagnostics)) continue;
    n_max = std::max(n_max, row.n);
    rows.push_back(row);
  }
  if (diagnostics.size() == errors_before && rows.empty())
    diagnostics.push_back({file, 0, 0, Severity::Error, "no coefficients"});
  if (diagnostics.size() != errors_before) return std::nullopt;
  MagneticModel model;
  model.impl_ = std::make_shared<const Impl>(std::move(name), epoch, n_max, rows);
  return model;
}

MagneticElements MagneticModel::at(double lat_deg, double lon_deg, double height_m, double year) const {
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  std::vector<double> m(9);  // geocentric = m x (east, north, up)
  double x = 0.0, y = 0.0, z = 0.0;
  earth.Forward(lat_deg, lon_deg, height_m, x, y, z, m);
  double gx = 0.0, gy = 0.0, gz = 0.0;
  impl_->sum(year - impl_->epoch_year, x, y, z, gx, gy, gz);
  // B = -grad(a V): the sum is V / a.
  const double bx = -kReferenceRadiusM * gx, by = -kReferenceRadiusM * gy, bz = -kReferenceRadiusM * gz;
  const double east = m[0] * bx + m[3] * by + m[6] * bz;
  const double north = m[1] * bx + m[4] * by + m[7] * bz;
  const double up = m[2] * bx + m[5] * by + m[8] * bz;
  MagneticElements e;
  e.north_nT = north;
  e.east_nT = east;
  e.down_nT = -up;
  e.declination_deg = units::rad_to_deg(std::atan2(east, north));
  e.inclination_deg = units::rad_to_deg(std::atan2(-up, std::hypot(north, east)));
  return e;
}

double MagneticModel::epoch_year() const { return impl_->epoch_year; }
int MagneticModel::degree() const { return impl_->degree; }
const std::string& MagneticModel::name() const { return impl_->name; }

const MagneticModel& wmm2025() {
  static const MagneticModel model = [] {
    std::vector<Diagnostic> unused;
    const std::optional<std::string_view> text = embedded_file("assets/magnetic/WMM2025.COF");
    std::optional<MagneticModel> m = MagneticModel::parse(text.value_or(""), "WMM2025.COF", unused);
    return std::move(m).value();  // the build embeds the file and the tests read it
  }();
  return model;
}

double decimal_year(std::int64_t unix_ms) {
  constexpr std::int64_t kMsPerDay = 86400000;
  const std::int64_t days = unix_ms >= 0 ? unix_ms / kMsPerDay : -((-unix_ms + kMsPerDay - 1) / kMsPerDay);
  std::int64_t year = 0;
  unsigned month = 0, day = 0;
  civil_from_days(days, year, month, day);
  const double start_ms = double(days_from_civil(year, 1, 1)) * double(kMsPerDay);
  const double length_ms = double(is_leap_year(year) ? 366 : 365) * double(kMsPerDay);
  return double(year) + (double(unix_ms) - start_ms) / length_ms;
}

double magnetic_year(std::optional<std::int64_t> start_unix_ms) {
  return std::clamp(decimal_year(start_unix_ms.value_or(kDefaultMagneticDateUnixMs)), kMagneticModelFirstYear,
                    kMagneticModelLastYear);
}

}  // namespace gyropanel
