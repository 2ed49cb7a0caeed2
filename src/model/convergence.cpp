#include "gyropanel/model/convergence.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <thread>

#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

// An error this close to rounding noise says nothing about the order.
bool measurable(double error_m, const FinalPosition& exact) {
  return error_m > 1e-11 * std::max(1.0, exact.path_length_m);
}

std::optional<long long> parse_int(std::string_view s) {
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

std::vector<int> seed_step_sweep() {
  std::vector<int> s(3000);
  for (int i = 0; i < 3000; ++i) s[std::size_t(i)] = i + 1;
  return s;
}

ConvergenceStudy run_convergence(const FlightPlan& plan, Integrator integrator, const std::vector<int>& steps,
                                 unsigned threads) {
  ConvergenceStudy study;
  study.integrator = integrator;
  study.exact = integrate_final(plan, SimOptions{1, Integrator::Exact});
  study.rows.resize(steps.size());

  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, unsigned(std::max<std::size_t>(1, steps.size())));
  // Largest n_p first so the threads finish together.
  std::vector<std::size_t> order(steps.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return steps[a] > steps[b]; });
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < order.size();) {
      ConvergenceRow& row = study.rows[order[i]];
      row.steps = steps[order[i]];
      row.result = integrate_final(plan, SimOptions{row.steps, integrator});
      row.error_m = distance_m(row.result.position, study.exact.position);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();

  compute_orders(study);
  return study;
}

void compute_orders(ConvergenceStudy& study) {
  study.observed_order.reset();
  for (auto& r : study.rows) r.order.reset();
  for (std::size_t i = 1; i < study.rows.size(); ++i) {
    const ConvergenceRow& a = study.rows[i - 1];
    ConvergenceRow& b = study.rows[i];
    if (a.steps != b.steps && measurable(a.error_m, study.exact) && measurable(b.error_m, study.exact)) {
      b.order = std::log(a.error_m / b.error_m) / std::log(double(b.steps) / a.steps);
      study.observed_order = b.order;
    }
  }
}

std::optional<std::vector<int>> parse_step_list(std::string_view text, std::string& error) {
  constexpr long long kMaxSteps = 100'000'000;
  auto check = [&](std::optional<long long> v, std::string_view what) -> std::optional<int> {
    if (!v) {
      error = "expected a whole number, got \"" + std::string(what) + "\"";
      return std::nullopt;
    }
    if (*v < 1 || *v > kMaxSteps) {
      error = "steps must be between 1 and " + std::to_string(kMaxSteps) + ", got " + std::to_string(*v);
      return std::nullopt;
    }
    return int(*v);
  };
  std::vector<int> out;
  if (const std::size_t dots = text.find(".."); dots != std::string_view::npos) {
    auto a = check(parse_int(text.substr(0, dots)), text.substr(0, dots));
    if (!a) return std::nullopt;
    auto b = check(parse_int(text.substr(dots + 2)), text.substr(dots + 2));
    if (!b) return std::nullopt;
    if (*b < *a || *b - *a >= 100000) {
      error = "a range A..B needs A <= B and at most 100000 values, got \"" + std::string(text) + "\"";
      return std::nullopt;
    }
    for (int v = *a; v <= *b; ++v) out.push_back(v);
    return out;
  }
  if (text.find(':') != std::string_view::npos) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= text.size(); ++i) {
      if (i == text.size() || text[i] == ':') {
        parts.push_back(text.substr(start, i - start));
        start = i + 1;
      }
    }
    if (parts.size() != 3) {
      error = "a range is A:B:K (from A to B, K log-spaced values), got \"" + std::string(text) + "\"";
      return std::nullopt;
    }
    auto a = check(parse_int(parts[0]), parts[0]);
    if (!a) return std::nullopt;
    auto b = check(parse_int(parts[1]), parts[1]);
    if (!b) return std::nullopt;
    auto k = parse_int(parts[2]);
    if (!k || *k < 1 || *k > 100000) {
      error = "the count K in A:B:K must be between 1 and 100000, got \"" + std::string(parts[2]) + "\"";
      return std::nullopt;
    }
    if (*b < *a) {
      error = "a range A:B:K needs A <= B, got " + std::to_string(*a) + ":" + std::to_string(*b);
      return std::nullopt;
    }
    for (long long i = 0; i < *k; ++i) {
      const double f = (*k == 1) ? 0.0 : double(i) / double(*k - 1);
      const int v =
          int(std::lround(std::exp(std::log(double(*a)) + f * (std::log(double(*b)) - std::log(double(*a))))));
      if (out.empty() || out.back() != v) out.push_back(v);
    }
    return out;
  }
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == ',') {
      const std::string_view item = text.substr(start, i - start);
      auto v = check(parse_int(item), item);
      if (!v) return std::nullopt;
      out.push_back(*v);
      start = i + 1;
    }
  }
  return out;
}

}  // namespace gyropanel
