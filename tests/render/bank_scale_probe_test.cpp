// Pixel probes on the attitude indicator's bank scale and sky pointer.
#include <gtest/gtest.h>

#include "support/probe_support.hpp"

namespace gyropanel::test {
namespace {

using gauges::InstrumentId;

gauges::PanelData banked(double roll_deg) {
  gauges::PanelData d;
  d.readings.ai_roll_deg = roll_deg;
  return d;
}

// The sky pointer's body: a little inside its tip.
float pointer_probe(const Dial& d) { return gauges::attitude_sky_pointer_tip(d.r) - 0.04f * d.r; }

TEST(BankScaleProbe, TheSkyPointerPointsUpAtTheZeroIndexInLevelFlight) {
  const Dial d = dial_of(InstrumentId::Attitude);
  const auto img = render_instrument(InstrumentId::Attitude, banked(0.0), 400, "bank-level");
  EXPECT_TRUE(is_symbol(at_polar(img, d, pointer_probe(d), 0.0f)));
  EXPECT_FALSE(is_symbol(at_polar(img, d, pointer_probe(d), 30.0f)));
  EXPECT_FALSE(is_symbol(at_polar(img, d, pointer_probe(d), -30.0f)));
}

TEST(BankScaleProbe, InARightBankTheSkyPointerSitsLeftOfTheIndexAtTheBank) {
  const Dial d = dial_of(InstrumentId::Attitude);
  // It keeps pointing at the sky, which turns anticlockwise in a right bank: at the left-hand
  // 30-degree mark in a 30-degree right bank, at the right-hand 60 in a 60-degree left bank.
  const auto right = render_instrument(InstrumentId::Attitude, banked(30.0), 400, "bank-right-30");
  EXPECT_TRUE(is_symbol(at_polar(right, d, pointer_probe(d), -30.0f)));
  EXPECT_FALSE(is_symbol(at_polar(right, d, pointer_probe(d), 0.0f)));
  EXPECT_FALSE(is_symbol(at_polar(right, d, pointer_probe(d), 30.0f)));
  const auto left = render_instrument(InstrumentId::Attitude, banked(-60.0), 400, "bank-left-60");
  EXPECT_TRUE(is_symbol(at_polar(left, d, pointer_probe(d), 60.0f)));
  EXPECT_FALSE(is_symbol(at_polar(left, d, pointer_probe(d), -60.0f)));
}

TEST(BankScaleProbe, TheMarksAreOnTheTopArcOnly) {
  const Dial d = dial_of(InstrumentId::Attitude);
  const auto img = render_instrument(InstrumentId::Attitude, banked(0.0));
  const float fr = gauges::face_radius(d.r);
  // Long marks at 30, 60 and 90 degrees reach 0.13 r in; the short ones at 10 and 20 only 0.07 r.
  for (const float a : {30.0f, 60.0f, 90.0f, -30.0f, -60.0f, -90.0f})
    EXPECT_TRUE(is_white(at_polar(img, d, fr - 0.10f * d.r, a))) << a;
  for (const float a : {10.0f, 20.0f, -10.0f, -20.0f}) {
    EXPECT_TRUE(is_white(at_polar(img, d, fr - 0.04f * d.r, a))) << a;
    EXPECT_FALSE(is_white(at_polar(img, d, fr - 0.10f * d.r, a))) << a;
  }
  // Nothing on the bottom arc (the seed's scale had marks and "90" there).
  for (float a = 100.0f; a <= 260.0f; a += 5.0f) EXPECT_FALSE(is_white(at_polar(img, d, fr - 0.05f * d.r, a))) << a;
}

}  // namespace
}  // namespace gyropanel::test
