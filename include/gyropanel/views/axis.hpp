#pragma once
// Plot axes without drawing: data <-> pixel mapping (linear or log10), "nice" 1-2-5 ticks,
// decade ticks for log axes, tick labels, and range padding.
#include <string>
#include <vector>

namespace gyropanel::views {

enum class AxisScale { Linear, Log10 };

struct Range {
  double lo = 0.0, hi = 1.0;
  double span() const { return hi - lo; }
  bool contains(double v) const { return v >= lo && v <= hi; }
};

// Maps values in [v0, v1] to pixels [p0, p1] (p1 < p0 is fine: a y axis grows upwards).
// Log10 needs v0, v1 > 0; values <= 0 map far beyond p0.
class AxisMap {
 public:
  AxisMap() = default;
  AxisMap(double v0, double v1, double p0, double p1, AxisScale scale = AxisScale::Linear);

  double to_px(double value) const;
  double to_value(double px) const;
  float px(double value) const { return float(to_px(value)); }

  double v0() const { return v0_; }
  double v1() const { return v1_; }
  double p0() const { return p0_; }
  double p1() const { return p1_; }
  AxisScale scale() const { return scale_; }
  Range range() const { return {v0_, v1_}; }
  // Pixels per unit of value (linear axes); the sign follows the pixel direction.
  double px_per_unit() const;

 private:
  double forward(double v) const;  // value -> linear parameter (log10 for log axes)
  double inverse(double u) const;
  double v0_ = 0.0, v1_ = 1.0, p0_ = 0.0, p1_ = 1.0;
  double u0_ = 0.0, u1_ = 1.0;
  AxisScale scale_ = AxisScale::Linear;
};

struct Tick {
  double value = 0.0;
  std::string label;
};

struct TickSet {
  double step = 0.0;          // major step (linear axes), 0 for log axes
  std::vector<Tick> major;    // labelled
  std::vector<double> minor;  // grid only, never on a major
};

// A round step (1, 2 or 5 x 10^k) giving about `target` divisions over span (> 0).
double nice_step(double span, int target);

// Ticks at the multiples of a 1-2-5 step inside [lo, hi] (ends included within rounding),
// with minor ticks between. A zero-width range gets one tick at its value; non-finite
// bounds give no ticks.
TickSet linear_ticks(double lo, double hi, int target = 6);

// Decades (1, 10, 100, ...) labelled, 2..9 x 10^k as minor ticks; wide ranges label every
// few decades, ranges under a decade also label the 2 and 5 multiples. lo, hi > 0.
TickSet log_ticks(double lo, double hi);

TickSet axis_ticks(const AxisMap& map, int target = 6);

// The label of a tick value on a grid of the given step: as many decimals as the step needs,
// exponent form ("2.5e9") for very large or very small magnitudes, never "-0".
std::string tick_label(double value, double step);

// [lo, hi] widened by fraction of its span on each side; a zero-width range is widened
// around its value (by 10 % of |value|, or by 1 at zero). Log axes pad by a factor.
Range padded_range(double lo, double hi, double fraction, AxisScale scale = AxisScale::Linear);

// [lo, hi] widened to the enclosing multiples of its nice step (for auto-scaled y axes).
Range nice_range(double lo, double hi, int target = 6);

}  // namespace gyropanel::views
