#include "gyropanel/gauges/panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "gyropanel/model/units.hpp"

namespace gyropanel::gauges {

namespace {

struct Name {
  InstrumentId id;
  const char* name;
};
constexpr Name kNames[] = {
    {InstrumentId::Compass, "compass"},
    {InstrumentId::Attitude, "attitude"},
    {InstrumentId::TurnSlip, "turn-slip"},
    {InstrumentId::Rpm, "rpm"},
    {InstrumentId::Altimeter, "altimeter"},
    {InstrumentId::Vsi, "vsi"},
    {InstrumentId::Airspeed, "airspeed"},
    {InstrumentId::Mach, "mach"},
    {InstrumentId::Fuel, "fuel"},
    {InstrumentId::Temperature, "temperature"},
    {InstrumentId::Pressure, "pressure"},
    {InstrumentId::Clock, "clock"},
    {InstrumentId::HeadingIndicator, "heading-indicator"},
};

// Panel units: 16 x 10.
constexpr float kPanelW = 16.0f, kPanelH = 10.0f;

void finish_box(Slot& s) {
  if (is_bar(s.id)) {
    s.box_min = ImVec2(std::floor(s.min.x), std::floor(s.min.y));
    s.box_max = ImVec2(std::ceil(s.max.x), std::ceil(s.max.y));
  } else {
    s.min = ImVec2(s.centre.x - s.radius, s.centre.y - s.radius);
    s.max = ImVec2(s.centre.x + s.radius, s.centre.y + s.radius);
    s.box_min = ImVec2(std::floor(s.min.x - 1.0f), std::floor(s.min.y - 1.0f));
    s.box_max = ImVec2(std::ceil(s.max.x + 1.0f), std::ceil(s.max.y + 1.0f));
  }
}

Slot round(InstrumentId id, ImVec2 c, float r, int index = 0) {
  Slot s;
  s.id = id;
  s.index = index;
  s.centre = c;
  s.radius = r;
  finish_box(s);
  return s;
}

Slot bar(InstrumentId id, ImVec2 min, ImVec2 max) {
  Slot s;
  s.id = id;
  s.min = min;
  s.max = max;
  s.centre = ImVec2((min.x + max.x) * 0.5f, (min.y + max.y) * 0.5f);
  finish_box(s);
  return s;
}

}  // namespace

const char* instrument_name(InstrumentId id) {
  for (const auto& n : kNames)
    if (n.id == id) return n.name;
  return "?";
}

std::optional<InstrumentId> parse_instrument(std::string_view name) {
  for (const auto& n : kNames)
    if (name == n.name) return n.id;
  if (name == "turn" || name == "turnslip" || name == "turn-and-slip") return InstrumentId::TurnSlip;
  if (name == "temp" || name == "oat") return InstrumentId::Temperature;
  if (name == "hi" || name == "dg" || name == "heading") return InstrumentId::HeadingIndicator;
  return std::nullopt;
}

std::vector<std::string> instrument_names() {
  std::vector<std::string> v;
  for (const auto& n : kNames) v.emplace_back(n.name);
  return v;
}

const char* compass_face_name(CompassFace face) {
  switch (face) {
    case CompassFace::Automatic: return "auto";
    case CompassFace::Wet: return "wet";
    case CompassFace::Seed: return "seed";
  }
  return "auto";
}

std::optional<CompassFace> parse_compass_face(std::string_view name) {
  for (const CompassFace f : {CompassFace::Automatic, CompassFace::Wet, CompassFace::Seed})
    if (name == compass_face_name(f)) return f;
  return std::nullopt;
}

bool shows_wet_compass(const PanelData& data) {
  return data.compass_face == CompassFace::Wet ||
         (data.compass_face == CompassFace::Automatic && data.mode == InstrumentMode::Real);
}

bool is_bar(InstrumentId id) { return id == InstrumentId::Temperature || id == InstrumentId::Pressure; }

PanelLayout layout_panel(ImVec2 min, ImVec2 max, int tank_count) {
  const float w = max.x - min.x, h = max.y - min.y;
  const float u = std::max(1e-3f, std::min(w / kPanelW, h / kPanelH));
  const ImVec2 o(std::round(min.x + (w - u * kPanelW) * 0.5f), std::round(min.y + (h - u * kPanelH) * 0.5f));
  const auto at = [&](float x, float y) { return ImVec2(o.x + x * u, o.y + y * u); };
  PanelLayout l;
  l.min = o;
  l.max = ImVec2(o.x + u * kPanelW, o.y + u * kPanelH);
  const float r = 1.5f * u;
  const float row1 = 1.65f, row2 = 4.85f;
  // Left: RPM and airspeed, the fuel tanks below them.
  l.slots.push_back(round(InstrumentId::Rpm, at(1.6f, row1), r));
  l.slots.push_back(round(InstrumentId::Airspeed, at(4.75f, row1), r));
  const int tanks = std::clamp(tank_count, 0, kMaxTanks);
  if (tanks > 0) {
    const float cell = 6.3f / float(std::max(3, tanks));
    const float fr = std::min(1.0f, cell * 0.47f) * u;
    const float x0 = 0.1f + (6.3f - cell * float(tanks)) * 0.5f;
    for (int i = 0; i < tanks; ++i)
      l.slots.push_back(round(InstrumentId::Fuel, at(x0 + cell * (float(i) + 0.5f), row2), fr, i));
  } else {  // no tanks (no engine): one blank fuel plate, as large as a tank's dial of three
    l.slots.push_back(round(InstrumentId::Fuel, at(3.25f, row2), std::min(1.0f, 2.1f * 0.47f) * u, 0));
  }
  // Right: altimeter, vertical speed, turn-and-slip; compass, attitude, Mach.
  l.slots.push_back(round(InstrumentId::Altimeter, at(7.9f, row1), r));
  l.slots.push_back(round(InstrumentId::Vsi, at(11.05f, row1), r));
  l.slots.push_back(round(InstrumentId::TurnSlip, at(14.2f, row1), r));
  l.slots.push_back(round(InstrumentId::Compass, at(7.9f, row2), r));
  l.slots.push_back(round(InstrumentId::Attitude, at(11.05f, row2), r));
  l.slots.push_back(round(InstrumentId::Mach, at(14.2f, row2), r));
  // Bottom: the two bars, the heading indicator under the attitude (as in a six-pack) and
  // the clock.
  l.slots.push_back(bar(InstrumentId::Temperature, at(0.2f, 6.75f), at(9.3f, 8.2f)));
  l.slots.push_back(bar(InstrumentId::Pressure, at(0.2f, 8.4f), at(9.3f, 9.85f)));
  l.slots.push_back(round(InstrumentId::HeadingIndicator, at(11.05f, 8.3f), 1.5f * u));
  l.slots.push_back(round(InstrumentId::Clock, at(14.2f, 8.3f), 1.5f * u));
  return l;
}

PanelBox gps_readout_box(const PanelLayout& l) {
  const float u = (l.max.x - l.min.x) / kPanelW;
  // The fuel dials end at 5.85 units at most and the temperature bar starts at 6.75.
  return {ImVec2(l.min.x + 0.2f * u, l.min.y + 6.02f * u), ImVec2(l.min.x + 1.55f * u, l.min.y + 6.59f * u)};
}

PanelLayout layout_single(InstrumentId id, ImVec2 min, ImVec2 max, int tank_count) {
  PanelLayout l;
  l.min = min;
  l.max = max;
  const float w = max.x - min.x, h = max.y - min.y;
  const ImVec2 c((min.x + max.x) * 0.5f, (min.y + max.y) * 0.5f);
  const float margin = std::max(2.0f, 0.02f * std::min(w, h));
  if (is_bar(id)) {
    const float bw = w - 2.0f * margin;
    const float bh = std::min(h - 2.0f * margin, bw * 0.16f);
    l.slots.push_back(bar(id, ImVec2(c.x - bw * 0.5f, c.y - bh * 0.5f), ImVec2(c.x + bw * 0.5f, c.y + bh * 0.5f)));
  } else if (id == InstrumentId::Fuel) {
    const int n = std::clamp(tank_count, 1, kMaxTanks);
    const float cell = w / float(n);
    const float r = std::min(cell, h) * 0.5f - margin;
    for (int i = 0; i < n; ++i) l.slots.push_back(round(id, ImVec2(min.x + cell * (float(i) + 0.5f), c.y), r, i));
  } else {
    l.slots.push_back(round(id, c, std::min(w, h) * 0.5f - margin));
  }
  return l;
}

std::string face_key(const Slot& s, const GaugeStyle& style, const PanelData& data) {
  char buf[256];
  const ImVec2 local(s.centre.x - s.box_min.x, s.centre.y - s.box_min.y);
  const std::string& tank =
      s.id == InstrumentId::Fuel ? data.tank_names[std::size_t(std::clamp(s.index, 0, kMaxTanks - 1))] : std::string();
  const char* face = s.id == InstrumentId::Compass ? (shows_wet_compass(data) ? "wet" : "seed") : "";
  std::snprintf(buf, sizeof buf, "%s%s#%d|%dx%d|%.3f,%.3f,%.3f|%.2fx%.2f|%s|%p|%p|%s", instrument_name(s.id), face,
                s.index, int(s.box_max.x - s.box_min.x), int(s.box_max.y - s.box_min.y), local.x, local.y, s.radius,
                s.max.x - s.min.x, s.max.y - s.min.y, unit_system_name(style.units), (const void*)style.fonts,
                (const void*)style.profile, tank.c_str());
  return buf;
}

void draw_slot_face(ImDrawList* dl, const Slot& s, ImVec2 off, const GaugeStyle& style, const PanelData& data) {
  const ImVec2 c(s.centre.x + off.x, s.centre.y + off.y);
  const ImVec2 mn(s.min.x + off.x, s.min.y + off.y), mx(s.max.x + off.x, s.max.y + off.y);
  const float r = s.radius;
  switch (s.id) {
    case InstrumentId::Compass:
      if (shows_wet_compass(data))
        draw_wet_compass_face(dl, c, r, style);
      else
        draw_compass_face(dl, c, r, style);
      break;
    case InstrumentId::Attitude: draw_attitude_face(dl, c, r, style); break;
    case InstrumentId::TurnSlip: draw_turn_slip_face(dl, c, r, style); break;
    case InstrumentId::Rpm: draw_rpm_face(dl, c, r, style); break;
    case InstrumentId::Altimeter: draw_altimeter_face(dl, c, r, style); break;
    case InstrumentId::Vsi: draw_vsi_face(dl, c, r, style); break;
    case InstrumentId::Airspeed: draw_airspeed_face(dl, c, r, style); break;
    case InstrumentId::Mach: draw_mach_face(dl, c, r, style); break;
    case InstrumentId::Fuel:
      draw_fuel_face(dl, c, r, data.tank_names[std::size_t(std::clamp(s.index, 0, kMaxTanks - 1))], style);
      break;
    case InstrumentId::Temperature: draw_temperature_face(dl, mn, mx, style); break;
    case InstrumentId::Pressure: draw_pressure_face(dl, mn, mx, style); break;
    case InstrumentId::Clock: draw_clock_face(dl, c, r, style); break;
    case InstrumentId::HeadingIndicator: draw_heading_indicator_face(dl, c, r, style); break;
  }
}

CompassReading compass_dial(const RealReadings& rd) { return read_compass(rd.compass_ind_deg); }

WetCompassReading wet_compass_dial(const PanelData& data) {
  return {data.readings.compass_ind_deg, data.compass_card_roll_deg, data.compass_card_pitch_deg};
}

AttitudeReading attitude_dial(const RealReadings& rd) { return {rd.ai_roll_deg, rd.ai_pitch_deg}; }

TurnSlipReading turn_slip_dial(const RealReadings& rd) {
  // The needle as the seed reads a turn rate (no lateral force: the ball is the reading's own).
  TurnSlipReading ts = read_turn_slip(rd.turn_ind_dps, 0.0, 1.0);
  ts.ball = rd.ball_ind;
  return ts;
}

double altimeter_dial_m(const RealReadings& rd) { return units::ft_to_m(rd.altimeter_ft); }

double vsi_dial_mps(const RealReadings& rd) { return units::ft_to_m(rd.vsi_ind_fpm) / 60.0; }

double window_value(const PanelData& data, double value) {
  return data.mode == InstrumentMode::Real ? value : std::numeric_limits<double>::quiet_NaN();
}

void draw_slot_indicators(ImDrawList* dl, const Slot& s, const GaugeStyle& style, const PanelData& data) {
  const RealReadings& rd = data.readings;
  const ImVec2 c = s.centre;
  const float r = s.radius;
  switch (s.id) {
    case InstrumentId::Compass:
      if (shows_wet_compass(data))
        draw_wet_compass_indicators(dl, c, r, wet_compass_dial(data), style);
      else
        draw_compass_indicators(dl, c, r, compass_dial(rd), style);
      break;
    case InstrumentId::Attitude:
      draw_attitude_indicators(dl, c, r, attitude_dial(rd), style);
      draw_attitude_flags(dl, c, r, rd, style);
      break;
    case InstrumentId::TurnSlip:
      draw_turn_slip_indicators(dl, c, r, turn_slip_dial(rd), style);
      draw_turn_slip_flags(dl, c, r, rd, style);
      break;
    case InstrumentId::Rpm:
      draw_rpm_indicators(dl, c, r, rd.rpm_ind, style);
      draw_rpm_flags(dl, c, r, rd, style);
      break;
    case InstrumentId::Altimeter: {
      const double altitude_m = altimeter_dial_m(rd);
      draw_altimeter_indicators(dl, c, r, read_altimeter(altitude_m), altitude_m, style);
      draw_altimeter_kollsman_window(dl, c, r, window_value(data, rd.kollsman_hpa), style);
      break;
    }
    case InstrumentId::Vsi: draw_vsi_indicators(dl, c, r, rd.vsi_ind_fpm, vsi_dial_mps(rd), style); break;
    case InstrumentId::Airspeed:
      draw_airspeed_indicators(dl, c, r, rd.ias_kt, style);
      draw_airspeed_tas_window(dl, c, r, window_value(data, rd.tas_kt), style);
      break;
    case InstrumentId::Mach: draw_mach_indicators(dl, c, r, rd.mach, style); break;
    case InstrumentId::Fuel: {
      const auto i = std::size_t(std::clamp(s.index, 0, kMaxTanks - 1));
      draw_fuel_indicators(dl, c, r, rd.tank_fuel_kg[i], data.tank_capacity_kg[i], style);
      break;
    }
    case InstrumentId::Temperature: draw_temperature_indicators(dl, s.min, s.max, rd.oat_ind_c, style); break;
    case InstrumentId::Pressure: draw_pressure_indicators(dl, s.min, s.max, rd.static_pressure_hpa, style); break;
    case InstrumentId::Clock:
      draw_clock_indicators(dl, c, r, data.clock, style);
      label_plate(dl, style, r * 0.085f,
                  ImVec2(c.x, next_line_y(style, c.y - r * 0.30f, r * 0.09f, r * 0.085f, -r * 0.17f)), colour::kMarkDim,
                  data.mode == InstrumentMode::Real ? "REAL" : "IDEAL");
      break;
    case InstrumentId::HeadingIndicator: draw_heading_indicator_indicators(dl, c, r, rd.heading_ind_deg, style); break;
  }
}

void draw_panel(ImDrawList* dl, const PanelLayout& layout, const PanelData& data, const GaugeStyle& style,
                FaceCache* cache, bool background) {
  if (background) dl->AddRectFilled(layout.min, layout.max, colour::kPanel);
  for (const Slot& s : layout.slots) {
    if (cache) {
      cache->draw_face(dl, s, face_key(s, style, data),
                       [&](ImDrawList* target, ImVec2 offset) { draw_slot_face(target, s, offset, style, data); });
    } else {
      draw_slot_face(dl, s, ImVec2(0, 0), style, data);
    }
  }
  GaugeStyle indicators = style;
  indicators.readouts = style.readouts && data.readouts;
  for (const Slot& s : layout.slots) draw_slot_indicators(dl, s, indicators, data);
  for (const Slot& s : layout.slots)
    if (is_covered(data, s.id)) draw_cover(dl, s, style);
  if (data.gps && layout.slots.size() > 1) {
    const PanelBox box = gps_readout_box(layout);
    draw_gps_readout(dl, box.min, box.max, *data.gps, style);
  }
}

bool is_covered(const PanelData& data, InstrumentId id) {
  const auto i = std::size_t(id);
  return i < data.covered.size() && data.covered[i];
}

namespace {

// The clock and the tanks: what the panel shows that is not an instrument's reading.
PanelData panel_frame_at(const Trajectory& trajectory, double t_s) {
  PanelData d;
  const FlightState state = trajectory.state_at(t_s);
  const FlightPlan& plan = trajectory.plan();
  const AircraftProfile& profile = trajectory.profile();
  d.clock.t_s = state.t_s;
  d.clock.duration_s = trajectory.duration_s();
  d.clock.maneuver = state.maneuver;
  d.clock.maneuver_count = plan.maneuver_count();
  // The compass card hangs along the apparent gravity: rolled against the case by the
  // specific force's sideways lean (as the ball is; none in a coordinated turn), pitched by the
  // attitude (the along-path acceleration's lean is left out).
  d.compass_card_roll_deg = std::atan2(state.lateral_accel_mps2, state.normal_accel_mps2) / units::kRadPerDeg;
  d.compass_card_pitch_deg = state.pitch_deg;
  if (!plan.settings.environment.wind.empty())
    d.gps = GpsReading{units::mps_to_kt(state.ground_speed_mps()), state.track_deg()};
  const auto& ms = plan.maneuvers;
  if (state.maneuver >= 0 && std::size_t(state.maneuver) < ms.size())
    d.clock.note = ms[std::size_t(state.maneuver)].note;
  for (std::size_t i = 0; i < profile.tanks.size() && i < d.tank_names.size(); ++i) {
    d.tank_names[i] = profile.tanks[i].name;
    d.tank_capacity_kg[i] = profile.tanks[i].capacity_kg;
  }
  return d;
}

}  // namespace

PanelData panel_data_at(const Trajectory& trajectory, double t_s) {
  PanelData d = panel_frame_at(trajectory, t_s);
  d.readings = ideal_readings(trajectory, FlightEnvironment{}, t_s);
  return d;
}

PanelData panel_data_at(RealInstruments& instruments, double t_s) {
  PanelData d = panel_frame_at(instruments.trajectory(), t_s);
  d.mode = instruments.mode();
  d.readings = instruments.readings_at(t_s);
  return d;
}

}  // namespace gyropanel::gauges
