// gyropanel trace: the state and the instrument readings as CSV at a fixed interval.
#include <cmath>
#include <cstdio>
#include <memory>

#include "gyropanel/cli/commands.hpp"
#include "gyropanel/cli/trace_rows.hpp"

namespace gyropanel::cli {
namespace {

struct TraceArgs {
  std::string flight;
  SimulationFlags sim;
  EnvironmentFlags environment;
  double every_s = 10.0;
};

}  // namespace

CommandRegistrar trace_command() {
  return {
      "trace", "CSV of the state and the instrument readings over time", [](CommandBuilder& cmd) {
        auto args = std::make_shared<TraceArgs>();
        cmd.option("FLIGHT", args->flight, "Maneuver table (CSV), or a lesson (TOML) to fly its flight").required();
        cmd.option("--every", args->every_s, "Seconds between rows (plus a row at the end)").positive().show_default();
        args->sim.add_to(cmd);
        args->environment.add_to(cmd);
        cmd.on_run([args]() -> int {
          int status = kExitOk;
          std::optional<SimulatedFlight> flight =
              simulate_for("trace", args->flight, args->sim, args->environment, status);
          if (!flight) return status;
          const Trajectory& t = *flight->trajectory;
          const long long rows = (long long)std::floor(t.duration_s() / args->every_s + 1e-9);
          if (rows > kMaxTraceRows) {
            std::fprintf(stderr, "gyropanel trace: --every %g gives %lld rows; use a larger interval\n", args->every_s,
                         rows);
            return kExitUsage;
          }
          std::printf("%s\n", trace_header().c_str());
          const auto print_row = [&](double t_s) {
            std::printf("%s\n", trace_row(trace_sample(*flight, t_s)).c_str());
          };
          // Not interop::grid_sample_times: that one also gives the end when i x every just
          // passes it by rounding (3 x 0.1 > 0.3), which this loop leaves out; kept as it was.
          for (long long i = 0; i <= rows; ++i) {
            const double t_s = double(i) * args->every_s;  // multiply, never accumulate
            if (t_s > t.duration_s()) break;
            print_row(t_s);
          }
          if (double(rows) * args->every_s < t.duration_s() - 1e-9) print_row(t.duration_s());
          return kExitOk;
        });
      }};
}

}  // namespace gyropanel::cli
