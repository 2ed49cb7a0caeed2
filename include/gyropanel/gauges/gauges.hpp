#pragma once
// The instruments of the seed's Figure 10. Each one has a face (drawn once and cached by the
// caller: the seed's draw-once technique) and indicators (drawn every frame over the face).
// draw_<name>() draws both. Everything is drawn from plain reading structs; no physics here.
#include <string>

#include <imgui.h>

#include "gyropanel/gauges/gauge_common.hpp"
#include "gyropanel/model/instrument_readings.hpp"
#include "gyropanel/model/instruments.hpp"

namespace gyropanel::gauges {

// Magnetic compass (section 2): N/E/S/W, 4 main and secondary divisions; the seed's airplane
// sketch (Appendix A) turns with the heading, the small needle points the opposite way.
void draw_compass_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style);
void draw_compass_indicators(ImDrawList* dl, ImVec2 c, float r, const CompassReading& reading, const GaugeStyle& style);
void draw_compass(ImDrawList* dl, ImVec2 c, float r, const CompassReading& reading, const GaugeStyle& style);

// The wet compass of a light aircraft, as the real instruments show it: a card seen from behind
// through a window, turning against a fixed lubber line. The card is marked on its rim and read
// from its back (FAA-H-8083-25, Pilot's Handbook of Aeronautical Knowledge, "Magnetic Compass":
// flying north, 33 is to the right of N, because the pilot views the card from its backside), so
// heading north the pilot sees 3 and 6 to the lubber line's left and 33 and 30 to its right.
// The card hangs along the apparent gravity and is free to tilt up to about 18 degrees (the same
// handbook): it rolls in the window as the ball does and rises as the nose pitches up.
struct WetCompassReading {
  double card_deg = 0.0;        // the card's reading at the lubber line, [0, 360)
  double card_roll_deg = 0.0;   // the card's roll against the case, + clockwise as seen
  double card_pitch_deg = 0.0;  // the case's pitch against the card, + nose up (the card rises)
};
inline constexpr double kCompassCardTiltLimitDeg = 18.0;
// Where things are in the wet compass's window, for the drawing and the tests.
struct WetCompassGeometry {
  ImVec2 window_min, window_max;  // the glass
  ImVec2 card_centre;             // the level card's centre line at the lubber line
  float card_radius;              // the card's rim radius as projected: a mark at phi deg off the lubber line sits
                                  // card_radius sin(phi) to one side
  float tick_top, short_tick, long_tick;  // marks hang from tick_top (below card_centre.y), 5 and 10 degree ones
  float label_dy;                         // the numbers' centres below card_centre.y
};
WetCompassGeometry wet_compass_geometry(ImVec2 c, float r);
// The x offset from the lubber line of the card's mark for mark_deg when the card reads card_deg
// (negative: to the pilot's left), or NaN when that mark is on the far side of the card.
float wet_card_mark_x(const WetCompassGeometry& g, double mark_deg, double card_deg);
void draw_wet_compass_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style);
void draw_wet_compass_indicators(ImDrawList* dl, ImVec2 c, float r, const WetCompassReading& reading,
                                 const GaugeStyle& style);

// Attitude indicator (section 3, Eqs 6-10): sky and ground split by the horizon chord, the
// pitch ladder moving with it, the fixed bank scale on the top arc (10, 20, 30, 45, 60 and 90
// degrees either side) and the sky pointer turning with the horizon.
void draw_attitude_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style);
void draw_attitude_indicators(ImDrawList* dl, ImVec2 c, float r, const AttitudeReading& reading,
                              const GaugeStyle& style);
void draw_attitude(ImDrawList* dl, ImVec2 c, float r, const AttitudeReading& reading, const GaugeStyle& style);
// The CAGED flag while the readings say the gyro is caged.
void draw_attitude_flags(ImDrawList* dl, ImVec2 c, float r, const RealReadings& readings, const GaugeStyle& style);
// Radius of the moving sky/ground sphere inside the roll-scale ring.
inline float attitude_sphere_radius(float r) { return r * 0.70f; }
// The sky pointer's tip radius: just inside the bank scale's marks.
inline float attitude_sky_pointer_tip(float r) { return face_radius(r) - 0.14f * r; }

// Turn-and-slip (section 4): L/R, 6 main divisions with 5 subdivisions, the standard-rate
// marks at +-kStandardRateNeedleDeg, the needle, and the ball in its curved tube.
void draw_turn_slip_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style);
void draw_turn_slip_indicators(ImDrawList* dl, ImVec2 c, float r, const TurnSlipReading& reading,
                               const GaugeStyle& style);
void draw_turn_slip(ImDrawList* dl, ImVec2 c, float r, const TurnSlipReading& reading, const GaugeStyle& style);
// The OFF flag while the readings say the turn coordinator has no power.
void draw_turn_slip_flags(ImDrawList* dl, ImVec2 c, float r, const RealReadings& readings, const GaugeStyle& style);
// Geometry shared with the tests: the turn needle's tip radius and the ball tube's arc.
inline float turn_needle_length(float r) { return r * 0.70f; }
inline float turn_scale_radius(float r) { return face_radius(r) * 0.97f; }
struct BallTube {
  ImVec2 centre;     // centre of the tube's arc (above the dial centre)
  float radius;      // arc radius
  float half_angle;  // half the arc's opening, degrees either side of straight down
  float ball_radius;
};
BallTube ball_tube(ImVec2 c, float r);
ImVec2 ball_position(const BallTube& tube, double ball);  // ball in -1 ... 1, + right

// Heading indicator (directional gyro, not in the seed): a card turning under a fixed airplane
// and lubber line.
void draw_heading_indicator_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style);
void draw_heading_indicator_indicators(ImDrawList* dl, ImVec2 c, float r, double heading_deg, const GaugeStyle& style);
void draw_heading_indicator(ImDrawList* dl, ImVec2 c, float r, double heading_deg, const GaugeStyle& style);

// What a real instrument shows beyond its pointer: a flag or a window. A NaN window is not
// drawn (the seed's ideal dials have none). Each instrument draws its own flags
// (draw_<name>_flags) from the readings, at flag_size_px of its radius.
void draw_flag(ImDrawList* dl, const GaugeStyle& style, ImVec2 centre, float size_px, const char* text);
inline float flag_size_px(float r) { return r * 0.11f; }

// A blanking plate where an aircraft without an engine (AircraftProfile::has_engine false, a
// glider) has no instrument: a plain plate, four screws and `label` ("NO ENGINE", "NO FUEL").
void draw_blank_plate(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style, const char* label);
inline constexpr ImU32 kBlankPlate = IM_COL32(58, 60, 66, 255);

// RPM (section 5): 5 main divisions, 5 subdivisions each. Without an engine the face is a
// blank plate reading NO ENGINE and the indicators draw nothing; so is the fuel's (NO FUEL).
void draw_rpm_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style);
void draw_rpm_indicators(ImDrawList* dl, ImVec2 c, float r, double rpm, const GaugeStyle& style);
void draw_rpm(ImDrawList* dl, ImVec2 c, float r, double rpm, const GaugeStyle& style);
// The NO FUEL flag once the readings say the engine stopped with the tanks dry.
void draw_rpm_flags(ImDrawList* dl, ImVec2 c, float r, const RealReadings& readings, const GaugeStyle& style);

// Altimeter: three pointers (100s, 1 000s, 10 000s of feet; of metres in SI).
void draw_altimeter_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style);
void draw_altimeter_indicators(ImDrawList* dl, ImVec2 c, float r, const AltimeterReading& reading, double altitude_m,
                               const GaugeStyle& style);
void draw_altimeter(ImDrawList* dl, ImVec2 c, float r, const AltimeterReading& reading, double altitude_m,
                    const GaugeStyle& style);
// The Kollsman window at 3 o'clock: the altimeter setting in hPa (inHg beside it in aviation units).
void draw_altimeter_kollsman_window(ImDrawList* dl, ImVec2 c, float r, double kollsman_hpa, const GaugeStyle& style);
// Where the window is, for a knob under the mouse: its centre.
inline ImVec2 kollsman_window_centre(ImVec2 c, float r) { return ImVec2(c.x + r * 0.52f, c.y); }

// Vertical speed: fpm (m/s in SI); 0 at 9 o'clock, climb clockwise.
void draw_vsi_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style);
void draw_vsi_indicators(ImDrawList* dl, ImVec2 c, float r, double vsi_fpm, double vertical_speed_mps,
                         const GaugeStyle& style);
void draw_vsi(ImDrawList* dl, ImVec2 c, float r, double vsi_fpm, double vertical_speed_mps, const GaugeStyle& style);

// Airspeed: knots (km/h in SI) with the profile's coloured arcs.
void draw_airspeed_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style);
void draw_airspeed_indicators(ImDrawList* dl, ImVec2 c, float r, double airspeed_kt, const GaugeStyle& style);
// The true airspeed window under the indicated read-out (real instruments).
void draw_airspeed_tas_window(ImDrawList* dl, ImVec2 c, float r, double tas_kt, const GaugeStyle& style);
void draw_airspeed(ImDrawList* dl, ImVec2 c, float r, double airspeed_kt, const GaugeStyle& style);

// Mach meter.
void draw_mach_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style);
void draw_mach_indicators(ImDrawList* dl, ImVec2 c, float r, double mach, const GaugeStyle& style);
void draw_mach(ImDrawList* dl, ImVec2 c, float r, double mach, const GaugeStyle& style);

// One fuel tank: E ... F, with the amount in kg.
void draw_fuel_face(ImDrawList* dl, ImVec2 c, float r, const std::string& tank_name, const GaugeStyle& style);
void draw_fuel_indicators(ImDrawList* dl, ImVec2 c, float r, double fuel_kg, double capacity_kg,
                          const GaugeStyle& style);
void draw_fuel(ImDrawList* dl, ImVec2 c, float r, const std::string& tank_name, double fuel_kg, double capacity_kg,
               const GaugeStyle& style);

// Horizontal bar indicators: outside air temperature (deg C) and static pressure (hPa).
void draw_temperature_face(ImDrawList* dl, ImVec2 min, ImVec2 max, const GaugeStyle& style);
void draw_temperature_indicators(ImDrawList* dl, ImVec2 min, ImVec2 max, double oat_c, const GaugeStyle& style);
void draw_pressure_face(ImDrawList* dl, ImVec2 min, ImVec2 max, const GaugeStyle& style);
void draw_pressure_indicators(ImDrawList* dl, ImVec2 min, ImVec2 max, double pressure_hpa, const GaugeStyle& style);
// The bar's inner track (where the fill goes), for the tests and the panel.
struct BarTrack {
  ImVec2 min, max;
};
BarTrack bar_track(ImVec2 min, ImVec2 max);

// Clock: flight time (hands and MM:SS), maneuver number and the maneuver's note.
struct ClockReading {
  double t_s = 0.0;
  double duration_s = 0.0;
  int maneuver = 0;
  int maneuver_count = 0;
  std::string note;
};
void draw_clock_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style);
void draw_clock_indicators(ImDrawList* dl, ImVec2 c, float r, const ClockReading& reading, const GaugeStyle& style);

// A GPS read-out: ground speed and track over the ground, as a GPS shows them, filling
// [box_min, box_max] (the panel draws it when the flight has a wind: gps_readout_box).
struct GpsReading {
  double ground_speed_kt = 0.0;
  double track_deg = 0.0;  // [0, 360)
};
void draw_gps_readout(ImDrawList* dl, ImVec2 box_min, ImVec2 box_max, const GpsReading& reading,
                      const GaugeStyle& style);
void draw_clock(ImDrawList* dl, ImVec2 c, float r, const ClockReading& reading, const GaugeStyle& style);

// "MM:SS" (or "H:MM:SS" past an hour) of a time in seconds.
std::string format_clock(double t_s);

}  // namespace gyropanel::gauges
