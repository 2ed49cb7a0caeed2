// gyropanel render: its options, parsed into a RenderRequest for the renderer
// (src/render/render_command.cpp), which checks and draws them.
#include <cstdio>
#include <memory>

#include "gyropanel/cli/commands.hpp"

namespace gyropanel::cli {

CommandRegistrar render_command(std::function<int(const RenderRequest&)> render) {
  return {"render", "Draw the panel (or one instrument) at a time into a PNG, headless", [render](CommandBuilder& cmd) {
            auto args = std::make_shared<RenderRequest>();
            auto sim = std::make_shared<SimulationFlags>();
            auto environment = std::make_shared<EnvironmentFlags>();
            cmd.option("FLIGHT", args->flight, "Maneuver table (CSV), or a lesson (TOML) to fly its flight").required();
            cmd.option("--at", args->at, "Flight time: SECONDS or MM:SS");
            cmd.option("--out", args->out, "Output PNG (with --frames: a directory)").required();
            cmd.option("--size", args->size, "Image size WxH").show_default();
            cmd.option("--instrument", args->instrument,
                       "Draw one instrument: compass, attitude, turn-slip, rpm, altimeter, vsi, "
                       "airspeed, mach, fuel, temperature, pressure, clock, heading-indicator");
            cmd.option("--frames", args->frames,
                       "FROM:TO:STEP in seconds: a numbered PNG sequence in the --out directory");
            cmd.option("--view", args->view,
                       "Draw an analysis view instead of the panel: path (Figure 13), speed (Figure 11), "
                       "displacement (Figure 12) or convergence (Figures 15-17); --at puts the replay "
                       "cursor and the aircraft there");
            cmd.option("--steps-list", args->steps_list,
                       "With --view convergence: the n_p to run, \"10,100,1000\", \"A:B:K\" (log-spaced) "
                       "or \"A..B\"; default 1..3000 (fewer, log-spaced, for big tables with rk4 or exact)");
            cmd.option("--units", args->units, "aviation (kt, ft, fpm) or si (km/h, m, m/s)")
                .one_of({"aviation", "si"})
                .show_default();
            cmd.option("--compass-face", args->compass_face,
                       "The magnetic compass: auto (the wet compass with real instruments, the seed's face "
                       "with ideal ones), wet or seed")
                .one_of({"auto", "wet", "seed"})
                .show_default();
            sim->add_to(cmd);
            environment->add_to(cmd);
            cmd.on_run([render, args, sim, environment]() -> int {
              args->aircraft_path = sim->aircraft_path;
              args->sim = sim->options();
              std::string error;
              const std::optional<SettingsOverride> settings = environment->override_given(error);
              if (!settings) {
                std::fprintf(stderr, "gyropanel render: %s\n", error.c_str());
                return kExitUsage;
              }
              args->settings = *settings;
              args->instruments = environment->mode();
              return render(*args);
            });
          }};
}

}  // namespace gyropanel::cli
