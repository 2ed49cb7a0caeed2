#pragma once
// What the command line asks of the layers that draw: the cockpit window and `render`. The
// parser (CLI11, in src/cli) fills these plain structs; the window and the renderer run them
// without knowing how the options were spelled.
#include <functional>
#include <string>

#include "gyropanel/model/flight_settings.hpp"
#include "gyropanel/model/kinematics.hpp"
#include "gyropanel/model/real_instruments.hpp"

namespace gyropanel::cli {

// `gyropanel [FLIGHT.csv] [--aircraft FILE] [--steps N] [--integrator S] [--units U]`
struct CockpitRequest {
  std::string flight;         // empty: the built-in flight 1
  std::string aircraft_path;  // empty: the built-in profile
  SimOptions sim;
  std::string units;  // "aviation", "si" or empty (as last time)
  InstrumentMode instruments = InstrumentMode::Real;
  SettingsOverride settings;  // the environment options, over each flight's own settings
};

// `gyropanel render FLIGHT --out PNG ...`: the options as given; the renderer checks them.
struct RenderRequest {
  std::string flight;
  std::string at;
  std::string out;
  std::string size = "1280x800";
  std::string instrument;
  std::string frames;
  std::string units = "aviation";
  std::string compass_face = "auto";  // auto (wet in real mode, the seed's in ideal), wet or seed
  std::string view;
  std::string steps_list;
  std::string aircraft_path;
  SimOptions sim;
  InstrumentMode instruments = InstrumentMode::Real;
  SettingsOverride settings;
};

// The parts of the program that need SDL and ImGui, when the build has them. Each returns an
// exit status (exit_codes.hpp). Empty: that part is not built (GYROPANEL_BUILD_APP=OFF).
struct Frontends {
  std::function<int(const CockpitRequest&)> cockpit;
  std::function<int(const RenderRequest&)> render;
};

}  // namespace gyropanel::cli
