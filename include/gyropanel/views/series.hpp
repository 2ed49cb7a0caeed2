#pragma once
// Plot data that draws in O(W log N) whatever N: a sampled series (x ascending) with a
// min/max pyramid over y, and the per-pixel-column decimation the plot draws from.
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "gyropanel/views/axis.hpp"

namespace gyropanel::views {

struct MinMax {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  bool empty() const { return !(min <= max); }
  // NaN never compares, so it is skipped: a gap in the data, not an extreme.
  void add(double v) {
    if (v < min) min = v;
    if (v > max) max = v;
  }
  void merge(const MinMax& o) {
    if (o.min < min) min = o.min;
    if (o.max > max) max = o.max;
  }
};

// Levels of min/max over aligned blocks of kFanout^k samples (k = 1, 2, ...), built once in
// O(N) with about N / (kFanout - 1) entries; any index range is then answered in
// O(kFanout x log N) instead of O(range).
class MinMaxPyramid {
 public:
  static constexpr std::size_t kFanout = 8;

  MinMaxPyramid() = default;
  explicit MinMaxPyramid(std::span<const double> y);

  // min and max of y[i0, i1); y must be the data the pyramid was built over.
  MinMax query(std::span<const double> y, std::size_t i0, std::size_t i1) const;

  std::size_t level_count() const { return levels_.size(); }
  std::size_t memory_bytes() const;

 private:
  std::vector<std::vector<MinMax>> levels_;  // levels_[k][j]: y[j F^(k+1), (j+1) F^(k+1))
};

// x (shared between series of one flight) ascending, y the values; the pyramid is built at
// construction. Throws std::invalid_argument when the sizes differ.
class SampledSeries {
 public:
  SampledSeries() = default;
  SampledSeries(std::shared_ptr<const std::vector<double>> x, std::vector<double> y);

  std::size_t size() const { return y_.size(); }
  bool empty() const { return y_.empty(); }
  std::span<const double> x() const { return x_ ? std::span<const double>(*x_) : std::span<const double>(); }
  std::span<const double> y() const { return y_; }
  const MinMaxPyramid& pyramid() const { return pyramid_; }

  MinMax y_range(std::size_t i0, std::size_t i1) const { return pyramid_.query(y_, i0, i1); }
  MinMax y_range() const { return y_range(0, size()); }
  // min and max of y over the samples with x in [x_lo, x_hi].
  MinMax y_range_in(double x_lo, double x_hi) const;
  Range x_range() const;

  std::size_t lower_index(double x) const;  // first sample with x_i >= x
  std::size_t upper_index(double x) const;  // first sample with x_i > x
  std::optional<std::size_t> nearest_index(double x) const;

 private:
  std::shared_ptr<const std::vector<double>> x_;
  std::vector<double> y_;
  MinMaxPyramid pyramid_;
};

// One pixel column of a decimated series: the samples [begin, end) whose x falls in the
// column, their y extremes, and the first and last values (for continuity between columns).
struct Column {
  std::size_t begin = 0, end = 0;
  double first = 0.0, last = 0.0;
  MinMax range;
  bool empty() const { return begin == end; }
};

// Column c covers x in [bounds[c], bounds[c+1]) (the last column also takes x == bounds[W]).
// bounds come from the plot's x mapping: bounds[c] = x value at pixel px0 + c.
std::vector<double> column_bounds(const AxisMap& x_map, double px0, int columns);

// Per-column decimation in O(W (log N + F log N)); out is reused to avoid allocating per frame.
void decimate(const SampledSeries& s, std::span<const double> bounds, std::vector<Column>& out);

}  // namespace gyropanel::views
