#pragma once
// The panel of the seed's Figure 10 (left: three fuel dials, RPM, airspeed; bottom:
// temperature and pressure bars; right: altimeter, vertical speed, turn-and-slip, compass,
// attitude, Mach) plus the flight clock, and the face cache interface.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <imgui.h>

#include "gyropanel/gauges/gauges.hpp"
#include "gyropanel/model/real_instruments.hpp"
#include "gyropanel/model/trajectory.hpp"

namespace gyropanel::gauges {

enum class InstrumentId {
  Compass,
  Attitude,
  TurnSlip,
  Rpm,
  Altimeter,
  Vsi,
  Airspeed,
  Mach,
  Fuel,
  Temperature,
  Pressure,
  Clock,
  HeadingIndicator,
};
inline constexpr int kInstrumentCount = 13;
const char* instrument_name(InstrumentId id);  // "compass", "turn-slip", ...
std::optional<InstrumentId> parse_instrument(std::string_view name);
std::vector<std::string> instrument_names();
bool is_bar(InstrumentId id);

// Where one instrument goes. Round ones use centre and radius; bars use min and max. box is
// the pixel-aligned rectangle the face occupies (what the face cache stores).
struct Slot {
  InstrumentId id = InstrumentId::Compass;
  int index = 0;  // tank number for Fuel
  ImVec2 centre{0, 0};
  float radius = 0.0f;
  ImVec2 min{0, 0}, max{0, 0};
  ImVec2 box_min{0, 0}, box_max{0, 0};
};

struct PanelLayout {
  ImVec2 min{0, 0}, max{0, 0};  // the panel's own rectangle (aspect 16:10, centred)
  std::vector<Slot> slots;
};

// The full panel, scaled to fit [min, max] keeping its 16:10 shape.
PanelLayout layout_panel(ImVec2 min, ImVec2 max, int tank_count);
// Where the full panel draws its GPS read-out (in a wind): left, in the strip between the fuel
// dials and the temperature bar, clear of every instrument's case.
struct PanelBox {
  ImVec2 min{0, 0}, max{0, 0};
};
PanelBox gps_readout_box(const PanelLayout& layout);
// One instrument centred and filling [min, max] (Fuel: every tank side by side).
PanelLayout layout_single(InstrumentId id, ImVec2 min, ImVec2 max, int tank_count);

// Which face the magnetic compass shows: automatic is the wet compass in real mode and the
// seed's face (the fixed card with the turning airplane) in ideal mode.
enum class CompassFace { Automatic, Wet, Seed };
const char* compass_face_name(CompassFace face);  // "auto", "wet", "seed"
std::optional<CompassFace> parse_compass_face(std::string_view name);

// What the panel draws at a time: the instruments' readings in the mode shown (the one readings
// type, both modes), the flight clock, and the tanks' names and capacities from the profile.
struct PanelData {
  RealReadings readings;
  InstrumentMode mode = InstrumentMode::Ideal;  // the seed's dials have no windows: drawn in Real only
  ClockReading clock;
  std::array<std::string, kMaxTanks> tank_names;
  std::array<double, kMaxTanks> tank_capacity_kg{};
  // A lesson's panel: the instruments under an instructor's cover at this time (indexed by
  // InstrumentId), and whether the digital read-outs are drawn (GaugeStyle::readouts).
  std::array<bool, kInstrumentCount> covered{};
  bool readouts = true;
  // The compass's face, and its card's tilt against the case from the flight's state (the
  // card hangs along the apparent gravity: rolled as the ball is, risen by the pitch).
  CompassFace compass_face = CompassFace::Automatic;
  double compass_card_roll_deg = 0.0;
  double compass_card_pitch_deg = 0.0;
  std::optional<GpsReading> gps;  // ground speed and track, drawn when the flight has a wind
};
bool shows_wet_compass(const PanelData& data);  // the face compass_face and the mode ask for
bool is_covered(const PanelData& data, InstrumentId id);
// The panel's data at t (clamped to the flight): the seed's ideal instruments
// (ideal_readings, with no failures and the standard day's windows).
PanelData panel_data_at(const Trajectory& trajectory, double t_s);
// The panel's data from the flight's instruments, in their mode (moves the instruments'
// cursor: one thread only).
PanelData panel_data_at(RealInstruments& instruments, double t_s);

// What each dial draws, derived from the readings: the one place the panel turns readings
// into the dials' own structs.
CompassReading compass_dial(const RealReadings& readings);
WetCompassReading wet_compass_dial(const PanelData& data);
AttitudeReading attitude_dial(const RealReadings& readings);
TurnSlipReading turn_slip_dial(const RealReadings& readings);
double altimeter_dial_m(const RealReadings& readings);  // the altimeter's reading in metres
double vsi_dial_mps(const RealReadings& readings);      // the VSI's reading in m/s
// A window's value (TAS, Kollsman): NaN, so not drawn, on the seed's ideal dials.
double window_value(const PanelData& data, double value);

// Caches dial faces. draw_face() must put the face of slot into dl: from its store when it
// has the face for this key, otherwise by calling draw (which draws the face into the given
// list with the given offset added to every coordinate) and storing the result.
class FaceCache {
 public:
  virtual ~FaceCache() = default;
  using FaceDrawer = std::function<void(ImDrawList* dl, ImVec2 offset)>;
  virtual void draw_face(ImDrawList* dl, const Slot& slot, const std::string& key, const FaceDrawer& draw) = 0;
};

// The cache key of a slot's face: instrument, tank, size, sub-pixel position, units, fonts
// and dial ranges.
std::string face_key(const Slot& slot, const GaugeStyle& style, const PanelData& data);

// Draws the face of one slot at offset (no cache).
void draw_slot_face(ImDrawList* dl, const Slot& slot, ImVec2 offset, const GaugeStyle& style, const PanelData& data);
void draw_slot_indicators(ImDrawList* dl, const Slot& slot, const GaugeStyle& style, const PanelData& data);

// An instructor's suction-cup cover over a slot: an opaque disc over a round dial (a rounded
// rectangle over a bar) with a cup in the middle and "COVERED" on it. Nothing of the dial
// shows through.
void draw_cover(ImDrawList* dl, const Slot& slot, const GaugeStyle& style);
inline constexpr ImU32 kCoverColour = IM_COL32(196, 78, 40, 255);  // the cover's rubber

// Draws every slot: faces from the cache (or directly when cache is nullptr), then the
// indicators, then the covers of the covered slots. With background set, first fills the
// panel's rectangle.
void draw_panel(ImDrawList* dl, const PanelLayout& layout, const PanelData& data, const GaugeStyle& style,
                FaceCache* cache, bool background = true);

}  // namespace gyropanel::gauges
