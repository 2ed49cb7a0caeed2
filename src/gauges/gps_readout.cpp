// The GPS read-out: ground speed and track in a small box (its place: gps_readout_box).
#include <cmath>
#include <cstdio>

#include "gyropanel/gauges/gauges.hpp"

namespace gyropanel::gauges {

void draw_gps_readout(ImDrawList* dl, ImVec2 min, ImVec2 max, const GpsReading& reading, const GaugeStyle& style) {
  const float h = max.y - min.y;
  dl->AddRectFilled(min, max, IM_COL32(12, 14, 12, 255), h * 0.12f);
  dl->AddRect(min, max, colour::kMarkDim, h * 0.12f);
  const ImU32 lcd = IM_COL32(120, 230, 140, 255);
  char gs[24], track[24];
  std::snprintf(gs, sizeof gs, "GS %3.0f KT", reading.ground_speed_kt);
  const double shown_track = std::fmod(std::round(reading.track_deg), 360.0);
  std::snprintf(track, sizeof track, "TRK %03.0f", shown_track == 0.0 ? 360.0 : shown_track);
  const float cx = (min.x + max.x) / 2;
  text_centred(dl, style, h * 0.2f, ImVec2(cx, min.y + h * 0.17f), colour::kMarkDim, "GPS");
  text_centred(dl, style, h * 0.28f, ImVec2(cx, min.y + h * 0.47f), lcd, gs);
  text_centred(dl, style, h * 0.28f, ImVec2(cx, min.y + h * 0.78f), lcd, track);
}

}  // namespace gyropanel::gauges
