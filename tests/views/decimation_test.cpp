// The min/max pyramid and the per-pixel-column decimation keep every extreme: compared with
// brute force on random data with spikes, at assorted sizes, zooms and column counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "gyropanel/views/series.hpp"

namespace gyropanel::views {
namespace {

MinMax brute(const std::vector<double>& y, std::size_t i0, std::size_t i1) {
  MinMax m;
  for (std::size_t i = i0; i < i1; ++i) m.add(y[i]);
  return m;
}

// A random walk with rare tall spikes, one sample wide, up and down.
std::vector<double> spiky(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> step(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> y(n);
  double v = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    v += step(rng);
    y[i] = v;
    if (u(rng) < 0.001) y[i] += (u(rng) < 0.5 ? -1.0 : 1.0) * 1e4 * (1.0 + u(rng));
  }
  return y;
}

std::shared_ptr<std::vector<double>> uniform_x(std::size_t n, double dx = 1.0) {
  auto x = std::make_shared<std::vector<double>>(n);
  for (std::size_t i = 0; i < n; ++i) (*x)[i] = double(i) * dx;
  return x;
}

TEST(MinMaxPyramid, EveryRangeQueryEqualsBruteForce) {
  for (std::size_t n : {1u, 7u, 8u, 9u, 63u, 64u, 65u, 511u, 4097u, 100000u}) {
    const auto y = spiky(n, unsigned(n));
    const MinMaxPyramid p(y);
    std::mt19937 rng(unsigned(n) + 1);
    std::uniform_int_distribution<std::size_t> idx(0, n);
    for (int q = 0; q < 2000; ++q) {
      std::size_t a = idx(rng), b = idx(rng);
      if (a > b) std::swap(a, b);
      const MinMax got = p.query(y, a, b), want = brute(y, a, b);
      ASSERT_EQ(got.empty(), want.empty()) << n << " [" << a << ", " << b << ")";
      if (!want.empty()) {
        ASSERT_EQ(got.min, want.min) << n << " [" << a << ", " << b << ")";
        ASSERT_EQ(got.max, want.max) << n << " [" << a << ", " << b << ")";
      }
    }
    // The whole series and the empty range.
    EXPECT_EQ(p.query(y, 0, n).min, *std::min_element(y.begin(), y.end()));
    EXPECT_EQ(p.query(y, 0, n).max, *std::max_element(y.begin(), y.end()));
    EXPECT_TRUE(p.query(y, 3, 3).empty());
  }
}

TEST(MinMaxPyramid, LevelsShrinkByTheFanoutAndStaySmall) {
  const std::vector<double> y(1'000'000, 1.0);
  const MinMaxPyramid p(y);
  EXPECT_EQ(p.level_count(), 6u);  // 125000, 15625, 1954, 245, 31, 4
  // About N / 7 entries of 16 bytes: well under the data's own 8 N bytes.
  EXPECT_LT(p.memory_bytes(), y.size() * sizeof(double) / 3);
}

TEST(MinMaxPyramid, NaNIsSkippedNotAnExtreme) {
  std::vector<double> y(1000, 0.0);
  y[10] = std::nan("");
  y[500] = 5.0;
  y[501] = -2.0;
  const MinMaxPyramid p(y);
  const MinMax m = p.query(y, 0, y.size());
  EXPECT_EQ(m.min, -2.0);
  EXPECT_EQ(m.max, 5.0);
}

// Brute-force columns: every sample goes to the column whose bounds hold its x.
std::vector<MinMax> brute_columns(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& bounds) {
  std::vector<MinMax> cols(bounds.size() - 1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] < bounds.front() || x[i] > bounds.back()) continue;
    // The column c with bounds[c] <= x < bounds[c + 1]; x == the last bound goes to the last.
    std::size_t c = std::size_t(std::upper_bound(bounds.begin(), bounds.end(), x[i]) - bounds.begin()) - 1;
    c = std::min(c, cols.size() - 1);
    cols[c].add(y[i]);
  }
  return cols;
}

void expect_columns_equal_brute_force(const SampledSeries& s, const AxisMap& map, int columns) {
  const std::vector<double> bounds = column_bounds(map, map.p0(), columns);
  std::vector<Column> cols;
  decimate(s, bounds, cols);
  const std::vector<double> x(s.x().begin(), s.x().end()), y(s.y().begin(), s.y().end());
  const auto want = brute_columns(x, y, bounds);
  ASSERT_EQ(cols.size(), want.size());
  MinMax all_got, all_want;
  std::size_t counted = 0;
  for (std::size_t c = 0; c < cols.size(); ++c) {
    ASSERT_EQ(cols[c].range.empty(), want[c].empty()) << "column " << c;
    if (want[c].empty()) continue;
    ASSERT_EQ(cols[c].range.min, want[c].min) << "column " << c;
    ASSERT_EQ(cols[c].range.max, want[c].max) << "column " << c;
    ASSERT_EQ(cols[c].first, y[cols[c].begin]);
    ASSERT_EQ(cols[c].last, y[cols[c].end - 1]);
    all_got.merge(cols[c].range);
    all_want.merge(want[c]);
    counted += cols[c].end - cols[c].begin;
  }
  // Every sample inside the visible range is in exactly one column; none is lost.
  const double lo = map.v0(), hi = map.v1();
  const auto inside = std::count_if(x.begin(), x.end(), [&](double v) { return v >= lo && v <= hi; });
  EXPECT_EQ(counted, std::size_t(inside));
  EXPECT_EQ(all_got.min, all_want.min);
  EXPECT_EQ(all_got.max, all_want.max);
}

TEST(Decimation, ColumnsEqualBruteForceOnSpikyData) {
  const std::size_t n = 200'000;
  auto x = uniform_x(n, 0.01);
  const SampledSeries s(x, spiky(n, 42));
  const double end = x->back();
  // The whole series, zoomed in, zoomed into an edge, off the end, at odd widths.
  expect_columns_equal_brute_force(s, AxisMap(0.0, end, 0.0, 1280.0), 1280);
  expect_columns_equal_brute_force(s, AxisMap(0.0, end, 100.0, 397.0), 297);
  expect_columns_equal_brute_force(s, AxisMap(123.4, 567.8, 0.0, 640.0), 640);
  expect_columns_equal_brute_force(s, AxisMap(-50.0, 20.0, 0.0, 333.0), 333);
  expect_columns_equal_brute_force(s, AxisMap(end - 3.0, end + 5.0, 0.0, 100.0), 100);
  expect_columns_equal_brute_force(s, AxisMap(0.0, end, 0.0, 1.0), 1);
}

TEST(Decimation, GlobalExtremesSurviveAtEveryWidth) {
  const std::size_t n = 1'000'003;  // not a multiple of the fan-out
  auto x = uniform_x(n);
  std::vector<double> y(n, 0.0);
  y[0] = -7.0;      // first sample
  y[n - 1] = 9.0;   // last sample
  y[123457] = 1e6;  // one-sample spikes mid-series
  y[765431] = -1e6;
  const SampledSeries s(x, y);
  for (int w : {1, 2, 3, 100, 999, 1280, 4096}) {
    std::vector<Column> cols;
    decimate(s, column_bounds(AxisMap(0.0, double(n - 1), 0.0, double(w)), 0.0, w), cols);
    MinMax all;
    for (const Column& c : cols) all.merge(c.range);
    EXPECT_EQ(all.max, 1e6) << w;
    EXPECT_EQ(all.min, -1e6) << w;
    EXPECT_EQ(cols.front().first, -7.0) << w;
    EXPECT_EQ(cols.back().last, 9.0) << w;
  }
}

TEST(Decimation, NonUniformAndLogAxes) {
  // Sample times that bunch up (like maneuvers of different lengths) on a log axis (n_p).
  auto x = std::make_shared<std::vector<double>>();
  std::vector<double> y;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 1; i <= 30000; ++i) {
    x->push_back(double(i));
    y.push_back(1000.0 + 500.0 / i * u(rng));
  }
  const SampledSeries s(x, y);
  expect_columns_equal_brute_force(s, AxisMap(1.0, 30000.0, 0.0, 800.0, AxisScale::Log10), 800);
  expect_columns_equal_brute_force(s, AxisMap(0.9, 40000.0, 0.0, 555.0, AxisScale::Log10), 555);
}

TEST(SampledSeries, NearestAndIndexSearch) {
  auto x = std::make_shared<std::vector<double>>(std::vector<double>{0.0, 1.0, 2.0, 4.0});
  const SampledSeries s(x, {10, 11, 12, 14});
  EXPECT_EQ(*s.nearest_index(-5.0), 0u);
  EXPECT_EQ(*s.nearest_index(0.4), 0u);
  EXPECT_EQ(*s.nearest_index(0.6), 1u);
  EXPECT_EQ(*s.nearest_index(3.1), 3u);
  EXPECT_EQ(*s.nearest_index(99.0), 3u);
  EXPECT_FALSE(SampledSeries().nearest_index(1.0));
  EXPECT_EQ(s.lower_index(2.0), 2u);
  EXPECT_EQ(s.upper_index(2.0), 3u);
  EXPECT_EQ(s.y_range_in(0.5, 2.0).min, 11.0);
  EXPECT_EQ(s.y_range_in(0.5, 2.0).max, 12.0);
  EXPECT_THROW(SampledSeries(x, {1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace gyropanel::views
