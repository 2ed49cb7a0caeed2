#pragma once
// Step-convergence study (the seed's Figures 14-17): the final position for many n_p.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/model/kinematics.hpp"

namespace gyropanel {

struct ConvergenceRow {
  int steps = 0;
  FinalPosition result;
  double error_m = 0.0;         // |final position - exact final position|
  std::optional<double> order;  // observed order against the previous row
};

struct ConvergenceStudy {
  Integrator integrator = Integrator::Euler;
  FinalPosition exact;  // the closed form, the reference
  std::vector<ConvergenceRow> rows;
  std::optional<double> observed_order;  // from the last two rows with measurable error
};

// How far a study running in the background has got.
struct ConvergenceProgress {
  enum class State { Idle, Running, Done, Cancelled };
  State state = State::Idle;
  double progress = 0.0;  // 0 ... 1, by work done (a run costs n_p steps)
  std::size_t rows_done = 0, rows_total = 0;
  bool running() const { return state == State::Running; }
};

// The seed's sweep: every n_p from 1 to 3000.
std::vector<int> seed_step_sweep();

// Runs integrate_final for every n_p, spread over `threads` threads (0 = all cores).
ConvergenceStudy run_convergence(const FlightPlan& plan, Integrator integrator, const std::vector<int>& steps,
                                 unsigned threads = 0);

// The observed order of every row against the previous one, and of the study (from the last
// two rows whose errors are above rounding noise). run_convergence calls it; so does a study
// assembled row by row in the background.
void compute_orders(ConvergenceStudy& study);

// "10,100,1000", "A:B:K" (K values from A to B, log-spaced, rounded, duplicates dropped) or
// "A..B" (every n_p from A to B, the seed's sweep).
// Returns nothing and sets error on a malformed list.
std::optional<std::vector<int>> parse_step_list(std::string_view text, std::string& error);

}  // namespace gyropanel
