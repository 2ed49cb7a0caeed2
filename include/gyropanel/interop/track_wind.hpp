#pragma once
// A recorded track fitted in a wind (`import --wind auto|none|FROM_DEG@KT`): the wind is given,
// or estimated from the track's circling (wind_estimate), and taken out of the fixes before
// the fit, so that the table's rows are the air's and its path, flown in that wind, is the
// track's. docs/interop.md describes it.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_fit.hpp"
#include "gyropanel/model/flight_plan.hpp"
#include "gyropanel/model/wind.hpp"

namespace gyropanel::interop {

struct ImportWindChoice {
  enum class Kind { Auto, None, Given } kind = Kind::Auto;
  WindLayer given;  // Given: one wind for every height
};

// "auto", "none" or FROM_DEG@KT (direction 0..360 deg, speed 0..200 kt); nothing for anything
// else, and *error says why.
std::optional<ImportWindChoice> parse_import_wind(std::string_view text, std::string* error = nullptr);

struct ImportedWind {
  std::optional<WindLayer> wind;  // the table's `#! wind`, none in calm air
  // For the report: "wind 250° at 12 kt, from 5 circles", "no wind: fewer than two full
  // circles", "wind 270° at 15 kt, as given", "no wind (--wind none)".
  std::string how;
};

// The time each of `times_s` (ascending, from the start) `plan` has been off the ground by the
// model's rule (on_ground, wind.hpp), in closed form: flown in a uniform wind w, it is at its
// air path plus w times this. Constant after the end of the flight.
std::vector<double> air_times_s(const FlightPlan& plan, const std::vector<double>& times_s);

// fit_track, in the wind `choice` gives: the fixes less the wind's drift while airborne are
// fitted (fit_track itself, on fixes moved in the local frame), their airborne time is taken
// again from the fitted table and the fit done again (up to 4 times) while that brings fixes
// back within the tolerance; a wind found by auto whose table misses more fixes than the calm
// fit's is not used (ImportedWind::how says so). The result's `fixes` are the air-relative ones its deviation is
// measured from (the same as the ground path's, flown in the wind, from the track's fixes).
TrackFit fit_track_in_wind(const std::vector<Fix>& fixes, const FitTolerance& tolerance, const ImportWindChoice& choice,
                           ImportedWind& wind);

}  // namespace gyropanel::interop
