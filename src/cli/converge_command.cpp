// gyropanel converge: the final position for many n_p (the seed's Figures 15-17) and the
// observed order of convergence against the closed form.
#include <charconv>
#include <cstdio>
#include <memory>

#include "gyropanel/cli/commands.hpp"
#include "gyropanel/cli/output.hpp"
#include "gyropanel/model/convergence.hpp"

namespace gyropanel::cli {
namespace {

struct ConvergeArgs {
  std::string flight;
  SimulationFlags sim;
  std::string steps = "1,10,100,1000,10000";
  unsigned threads = 0;
  bool csv = false;
  bool json = false;
};

std::string order_text(const std::optional<double>& order) {
  if (!order) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", *order);
  return buf;
}

// printf's "%.<digits>g", through std::to_chars: the same characters, without the
// multi-precision arithmetic that made printing 3000 rows cost more than computing them.
void append_g(std::string& out, double value, int digits) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, digits);
  out.append(buf, r.ptr);
}

void print_csv(const ConvergenceStudy& s) {
  std::string out = "steps,x_m,y_m,z_m,path_length_m,error_m,order\n";
  out.reserve(out.size() + s.rows.size() * 112);
  for (const ConvergenceRow& r : s.rows) {
    out += std::to_string(r.steps);
    for (const double v : {r.result.position.x, r.result.position.y, r.result.position.z, r.result.path_length_m}) {
      out += ',';
      append_g(out, v, 17);
    }
    out += ',';
    append_g(out, r.error_m, 6);
    out += ',';
    out += order_text(r.order);
    out += '\n';
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
}

void print_json(const std::string& flight, const ConvergenceStudy& s) {
  std::string out =
      "{\"file\": " + json_string(flight) + ", \"integrator\": " + json_string(integrator_name(s.integrator));
  out += ", \"exact\": {\"x_m\": " + json_number(s.exact.position.x) + ", \"y_m\": " + json_number(s.exact.position.y) +
         ", \"z_m\": " + json_number(s.exact.position.z) +
         ", \"path_length_m\": " + json_number(s.exact.path_length_m) + "}";
  out += ", \"observed_order\": " + (s.observed_order ? json_number(*s.observed_order) : "null");
  out += ", \"rows\": [";
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    const ConvergenceRow& r = s.rows[i];
    out += (i ? ", " : "") + std::string("{\"steps\": ") + std::to_string(r.steps) +
           ", \"x_m\": " + json_number(r.result.position.x) + ", \"y_m\": " + json_number(r.result.position.y) +
           ", \"z_m\": " + json_number(r.result.position.z) +
           ", \"path_length_m\": " + json_number(r.result.path_length_m) + ", \"error_m\": " + json_number(r.error_m) +
           ", \"order\": " + (r.order ? json_number(*r.order) : "null") + "}";
  }
  std::printf("%s]}\n", out.c_str());
}

void print_text(const std::string& flight, const ConvergenceStudy& s) {
  std::printf("%s: convergence of %s against the closed form\n", flight.c_str(), integrator_name(s.integrator));
  std::printf("exact            x %14.4f m   y %14.4f m   z %12.4f m   path %14.4f m\n", s.exact.position.x,
              s.exact.position.y, s.exact.position.z, s.exact.path_length_m);
  std::printf("%10s %16s %16s %14s %16s %12s %7s\n", "steps", "x_m", "y_m", "z_m", "path_length_m", "error_m", "order");
  for (const ConvergenceRow& r : s.rows)
    std::printf("%10d %16.4f %16.4f %14.4f %16.4f %12.4g %7s\n", r.steps, r.result.position.x, r.result.position.y,
                r.result.position.z, r.result.path_length_m, r.error_m, order_text(r.order).c_str());
  if (s.observed_order)
    std::printf("observed order of convergence: %.3f\n", *s.observed_order);
  else
    std::printf("observed order of convergence: not measurable (errors at rounding level)\n");
}

}  // namespace

CommandRegistrar converge_command() {
  return {"converge", "Final position for many step counts n_p, and the observed order of convergence",
          [](CommandBuilder& cmd) {
            auto args = std::make_shared<ConvergeArgs>();
            cmd.option("FLIGHT", args->flight, "Maneuver table (CSV)").required();
            args->sim.add_to(cmd, /*with_steps=*/false);
            cmd.option("--steps", args->steps,
                       "Step counts: a list 10,100,1000; A:B:K for K log-spaced values; A..B for all")
                .show_default();
            cmd.option("--threads", args->threads, "Worker threads (0 = one per core)").in_range(0u, 256u);
            const OptionRef csv = cmd.flag("--csv", args->csv, "CSV: steps,x_m,y_m,z_m,path_length_m,error_m,order");
            cmd.flag("--json", args->json, "One JSON object").excludes(csv);
            cmd.on_run([args]() -> int {
              std::string error;
              const auto steps = parse_step_list(args->steps, error);
              if (!steps) {
                std::fprintf(stderr, "gyropanel converge: --steps: %s\n", error.c_str());
                return kExitUsage;
              }
              auto inputs = load_inputs(args->flight, args->sim.aircraft_path);
              if (!inputs) {
                return kExitBadInput;
              }
              const ConvergenceStudy study =
                  run_convergence(inputs->plan, args->sim.options().integrator, *steps, args->threads);
              if (args->csv)
                print_csv(study);
              else if (args->json)
                print_json(args->flight, study);
              else
                print_text(args->flight, study);
              return kExitOk;
            });
          }};
}

}  // namespace gyropanel::cli
