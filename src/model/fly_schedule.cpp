// The control schedule's reader (every problem collected, FILE:LINE:COL) and the flight it
// asks for, stepped at the point-mass model's fixed step.
#include "gyropanel/model/fly_schedule.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "gyropanel/model/csv.hpp"
#include "gyropanel/model/table_number.hpp"

namespace gyropanel {
namespace {

struct ControlColumn {
  std::string_view name;
  double lo, hi;
};
constexpr std::array<ControlColumn, 4> kControlColumns{{
    {"t_s", 0.0, kMaxFlySeconds},
    {"aileron", -1.0, 1.0},
    {"elevator", -1.0, 1.0},
    {"throttle", 0.0, 1.0},
}};

class ControlReader {
 public:
  explicit ControlReader(const std::string& file) : file_(file) {}

  ControlReadResult read(std::string_view text) {
    const csv::Document doc = csv::parse(text);
    for (const csv::Problem& p : doc.problems) error(p.at.line, p.at.column, p.message);
    if (doc.records.empty()) {
      error(0, 0, "no header; a control file starts with t_s,aileron,elevator,throttle");
    } else if (read_header(doc.records.front())) {
      for (std::size_t i = 1; i < doc.records.size(); ++i) read_row(doc.records[i]);
      check_schedule(doc);
    }
    result_.ok = !has_errors(result_.diagnostics);
    if (!result_.ok) result_.schedule.rows.clear();
    return std::move(result_);
  }

 private:
  void error(int line, int column, std::string message) {
    result_.diagnostics.push_back(Diagnostic{file_, line, column, Severity::Error, std::move(message)});
  }

  bool read_header(const csv::Record& header) {
    bool ok = header.fields.size() == kControlColumns.size();
    for (std::size_t i = 0; ok && i < header.fields.size(); ++i) ok = header.fields[i].text == kControlColumns[i].name;
    if (!ok) error(header.line, 1, "the header must be t_s,aileron,elevator,throttle");
    return ok;
  }

  void read_row(const csv::Record& r) {
    if (r.fields.size() != kControlColumns.size()) {
      error(r.line, 1, "expected 4 fields (t_s,aileron,elevator,throttle), got " + std::to_string(r.fields.size()));
      return;
    }
    std::array<double, 4> v{};
    bool ok = true;
    for (std::size_t i = 0; i < v.size(); ++i) ok = read_value(r.fields[i], kControlColumns[i], v[i]) && ok;
    if (ok) result_.schedule.rows.push_back(ControlRow{v[0], FlyControls{v[1], v[2], v[3]}, r.line});
  }

  bool read_value(const csv::Field& f, const ControlColumn& c, double& into) {
    const detail::Number n = detail::parse_number(f.text);
    if (n.error != detail::NumberError::None) {
      error(f.start.line, f.start.column, detail::number_error_message(c.name, f.text, n.error));
      return false;
    }
    if (!(n.value >= c.lo && n.value <= c.hi)) {
      std::ostringstream m;
      m << c.name << " must be in " << c.lo << " .. " << c.hi << ", got " << detail::got(f.text);
      error(f.start.line, f.start.column, m.str());
      return false;
    }
    into = n.value;
    return true;
  }

  void check_schedule(const csv::Document& doc) {
    const std::vector<ControlRow>& rows = result_.schedule.rows;
    if (has_errors(result_.diagnostics)) return;
    if (rows.size() < 2) {
      const int line = doc.records.back().line;
      error(line, 0, "a flight needs two rows or more: the first at t_s 0, the last at the flight's end");
      return;
    }
    if (rows.front().t_s != 0.0) error(rows.front().line, 1, "the first row's t_s must be 0");
    for (std::size_t i = 1; i < rows.size(); ++i)
      if (!(rows[i].t_s > rows[i - 1].t_s)) error(rows[i].line, 1, "t_s must be later than the row before's");
  }

  std::string file_;
  ControlReadResult result_;
};

long long step_index(double t_s) { return std::llround(t_s / kPointMassStepS); }

}  // namespace

ControlReadResult read_control_schedule_text(std::string_view text, const std::string& file_name) {
  return ControlReader(file_name).read(text);
}

ControlReadResult read_control_schedule_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ControlReadResult r;
    r.diagnostics.push_back(Diagnostic{path, 0, 0, Severity::Error, "cannot open the control file"});
    return r;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return read_control_schedule_text(text.str(), path);
}

FlownPath fly_schedule(const PointMassAircraft& aircraft, const PointMassState& start, const ControlSchedule& schedule,
                       double field_elevation_m) {
  FlownPath path;
  PointMassState s = start;
  s.t_s = 0.0;
  s.throttle = schedule.rows.front().controls.throttle;
  path.samples.push_back(s);
  const long long steps_per_sample = std::llround(kFlownSampleS / kPointMassStepS);
  const long long last_step = step_index(schedule.rows.back().t_s);
  std::size_t row = 0;
  for (long long k = 0; k < last_step; ++k) {
    while (row + 1 < schedule.rows.size() && step_index(schedule.rows[row + 1].t_s) <= k) ++row;
    point_mass_step(s, aircraft, schedule.rows[row].controls, field_elevation_m);
    s.t_s = double(k + 1) * kPointMassStepS;  // counted, not summed: no drift of the clock
    if ((k + 1) % steps_per_sample == 0 || k + 1 == last_step) {
      path.samples.push_back(s);
      if (s.stalled) ++path.stalled_samples;
    }
  }
  return path;
}

}  // namespace gyropanel
