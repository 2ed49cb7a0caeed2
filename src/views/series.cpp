#include "gyropanel/views/series.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gyropanel::views {

MinMaxPyramid::MinMaxPyramid(std::span<const double> y) {
  constexpr std::size_t F = kFanout;
  if (y.size() <= F) return;  // a direct scan is as fast
  // Level 0 straight from the data, each further level from the one below.
  std::vector<MinMax> level((y.size() + F - 1) / F);
  for (std::size_t j = 0; j < level.size(); ++j) {
    const std::size_t e = std::min(y.size(), (j + 1) * F);
    for (std::size_t i = j * F; i < e; ++i) level[j].add(y[i]);
  }
  levels_.push_back(std::move(level));
  while (levels_.back().size() > F) {
    const auto& below = levels_.back();
    std::vector<MinMax> up((below.size() + F - 1) / F);
    for (std::size_t j = 0; j < up.size(); ++j) {
      const std::size_t e = std::min(below.size(), (j + 1) * F);
      for (std::size_t i = j * F; i < e; ++i) up[j].merge(below[i]);
    }
    levels_.push_back(std::move(up));
  }
}

std::size_t MinMaxPyramid::memory_bytes() const {
  std::size_t n = 0;
  for (const auto& l : levels_) n += l.capacity() * sizeof(MinMax);
  return n;
}

MinMax MinMaxPyramid::query(std::span<const double> y, std::size_t i0, std::size_t i1) const {
  constexpr std::size_t F = kFanout;
  MinMax r;
  i1 = std::min(i1, y.size());
  if (i0 >= i1) return r;
  // Raw samples up to the first block boundary and back from the last one...
  if (i1 - i0 < 2 * F || levels_.empty()) {
    for (std::size_t i = i0; i < i1; ++i) r.add(y[i]);
    return r;
  }
  std::size_t lo = i0, hi = i1;
  for (; lo < hi && lo % F; ++lo) r.add(y[lo]);
  for (; hi > lo && hi % F; --hi) r.add(y[hi - 1]);
  lo /= F;
  hi /= F;
  // ...then, level by level, the partial blocks at both ends, climbing to coarser blocks.
  for (std::size_t k = 0; lo < hi; ++k) {
    const auto& level = levels_[k];
    const bool top = k + 1 == levels_.size();
    if (top || hi - lo < 2 * F) {
      for (std::size_t j = lo; j < hi; ++j) r.merge(level[j]);
      break;
    }
    for (; lo < hi && lo % F; ++lo) r.merge(level[lo]);
    for (; hi > lo && hi % F; --hi) r.merge(level[hi - 1]);
    lo /= F;
    hi /= F;
  }
  return r;
}

SampledSeries::SampledSeries(std::shared_ptr<const std::vector<double>> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  if (!x_ || x_->size() != y_.size()) throw std::invalid_argument("series x and y sizes differ");
  pyramid_ = MinMaxPyramid(y_);
}

std::size_t SampledSeries::lower_index(double x) const {
  const auto xs = this->x();
  return std::size_t(std::lower_bound(xs.begin(), xs.end(), x) - xs.begin());
}

std::size_t SampledSeries::upper_index(double x) const {
  const auto xs = this->x();
  return std::size_t(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin());
}

std::optional<std::size_t> SampledSeries::nearest_index(double x) const {
  if (empty() || std::isnan(x)) return std::nullopt;
  const auto xs = this->x();
  const std::size_t i = lower_index(x);
  if (i == 0) return 0;
  if (i == xs.size()) return xs.size() - 1;
  return (x - xs[i - 1] <= xs[i] - x) ? i - 1 : i;
}

MinMax SampledSeries::y_range_in(double x_lo, double x_hi) const {
  return y_range(lower_index(x_lo), upper_index(x_hi));
}

Range SampledSeries::x_range() const {
  if (empty()) return {0.0, 0.0};
  return {x().front(), x().back()};
}

std::vector<double> column_bounds(const AxisMap& x_map, double px0, int columns) {
  std::vector<double> b(std::size_t(std::max(columns, 0)) + 1);
  for (std::size_t c = 0; c < b.size(); ++c) b[c] = x_map.to_value(px0 + double(c));
  // The axis's exact ends, not their round trip through pixels, so no end sample is lost.
  if (std::fabs(x_map.p0() - px0) < 1e-6) b.front() = x_map.v0();
  if (std::fabs(x_map.p1() - (px0 + double(columns))) < 1e-6) b.back() = x_map.v1();
  return b;
}

void decimate(const SampledSeries& s, std::span<const double> bounds, std::vector<Column>& out) {
  out.clear();
  if (bounds.size() < 2) return;
  const auto xs = s.x();
  const auto ys = s.y();
  out.resize(bounds.size() - 1);
  // Each column's start is the previous column's end: one binary search per column, over
  // the remaining samples only.
  std::size_t begin = s.lower_index(bounds[0]);
  for (std::size_t c = 0; c + 1 < bounds.size(); ++c) {
    const bool last = c + 2 == bounds.size();
    const double b = bounds[c + 1];
    const auto from = xs.begin() + std::ptrdiff_t(begin);
    const auto it = last ? std::upper_bound(from, xs.end(), b) : std::lower_bound(from, xs.end(), b);
    const std::size_t end = std::size_t(it - xs.begin());
    Column& col = out[c];
    col.begin = begin;
    col.end = end;
    if (end > begin) {
      col.first = ys[begin];
      col.last = ys[end - 1];
      col.range = s.pyramid().query(ys, begin, end);
    } else {
      col.range = MinMax{};
    }
    begin = end;
  }
}

}  // namespace gyropanel::views
