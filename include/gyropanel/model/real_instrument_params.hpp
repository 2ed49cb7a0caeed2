#pragma once
// The aircraft and instrument constants the `real` instrument mode needs, with defaults for a
// Cessna-172-class trainer (a strut-braced, fixed-gear four-seater with a 160 hp engine and a
// fixed-pitch propeller). Meant to be carried by the aircraft profile; each default says where
// it comes from. "FG" is FlightGear's src/Instrumentation (read for the facts only).
namespace gyropanel {

struct RealInstrumentParams {
  // ---- simulation ----
  double step_s = 0.05;                 // the instruments' own fixed step (20 Hz); a model choice,
                                        // small against every time constant below (>= 1 s)
  double checkpoint_interval_s = 10.0;  // full dynamic state kept every this many seconds

  // ---- airframe (drag polar CD = CD0 + k CL^2) ----
  double mass_kg = 1043.0;         // 2300 lb, a C172 at a typical training weight (MTOW 2450 lb);
                                   // held constant (the fuel burnt is not subtracted)
  double wing_area_m2 = 16.17;     // 174 ft^2 (C172 POH)
  double cd0 = 0.031;              // zero-lift drag: published C172 estimates are 0.027-0.032
  double induced_drag_k = 0.0566;  // 1 / (pi e AR), AR = 7.5 (36 ft span), Oswald e = 0.75
  double cl_max = 1.6;             // beyond this lift coefficient the wheels carry the rest
                                   // (take-off roll); clean C172 CLmax is about 1.5-1.6
  double rolling_friction = 0.02;  // tyres on a paved runway, the textbook value
  double load_factor_max = 3.8;    // the limit load factors of the normal category (CS-23 /
  double load_factor_min = -1.52;  // FAR 23.337): what the point-mass aircraft flies within

  // ---- engine and fixed-pitch propeller ----
  // Engine RPM limits come from the aircraft profile (rpm_idle, rpm_max). The propeller
  // absorbs P = K (rho / rho0) (n^3 - b V n^2), a power coefficient falling linearly with
  // advance ratio to zero at windmilling; K and b follow from the two calibration points below,
  // so the windmilling RPM is n = b V and full power at rest turns static_rpm_full_power.
  double max_power_kw = 119.0;                 // 160 hp at sea level (Lycoming O-320-D2J, C172P)
  double static_rpm_full_power = 2300.0;       // full-throttle static RPM, C172P POH 2300-2420
  double full_power_rpm_max_speed_kt = 110.0;  // TAS at which full power turns the profile's
                                               // rpm_max at sea level (about what a C172 does)
  double prop_efficiency = 0.80;               // thrust power / shaft power, constant: a good
                                               // fixed-pitch propeller's peak (McCormick)
  // Thrust T = K_T (rho / rho0) (n^2 - b_T V n), a thrust coefficient falling linearly with
  // advance ratio: K_T from the static thrust at static_rpm_full_power, b_T so that full power
  // at full_power_rpm_max_speed_kt gives thrust power = prop_efficiency x shaft power.
  double static_thrust_n = 2300.0;  // full-throttle static thrust at sea level: about 520 lbf for a
                                    // 160 hp trainer (momentum theory's ideal is about 4 600 N)
  double bsfc_kg_per_kwh = 0.27;    // 0.44 lb/hp/h, a carburetted Lycoming at cruise
                                    // (the guide: 0.25-0.30 kg/kWh)
  double rpm_lag_s = 1.0;           // engine and propeller inertia, first order
  // Power available falls with density: Gagg-Ferrar, P = P0 (1.132 sigma - 0.132).

  // ---- roll-in, turn coordinator, ball ----
  double roll_rate_dps = 15.0;          // roll rate into and out of turns (the issue: 10-20 deg/s)
  double turn_lag_s = 1.5;              // turn needle (FAA: about 1-2 s; FG uses 2 s)
  double turn_roll_rate_gain = 0.15;    // needle deg/s per deg/s of roll rate: FG's turn
                                        // coordinator, roll rate / 20 + yaw rate / 3 in standard rates
  double turn_needle_stop_dps = 7.5;    // 2.5 x standard rate, the needle's stop
  double ball_lag_s = 1.0;              // FG slip_skid_ball.cxx
  double ball_full_scale_ratio = 0.15;  // lateral / normal specific force at the stop (the ideal
                                        // model's gain, instruments.cpp)

  // ---- gyros (FG gyro.cxx): spin in [0, 1] ----
  double gyro_spin_up_per_s = 0.25;        // times the power fraction (about 4 s from rest)
  double gyro_spin_down_per_s = 0.005;     // with no power (about 200 s to stop)
  double vacuum_full_suction_rpm = 700.0;  // engine-driven pump with a regulator: full suction
                                           // (5 inHg) from idle RPM up, proportional below

  // ---- attitude indicator ----
  double ai_bank_limit_deg = 110.0;            // PHAK 8-19: 100-110 deg in bank
  double ai_pitch_limit_deg = 70.0;            // PHAK 8-19: 60-70 deg in pitch
  double ai_erection_rate_dpm = 2.5;           // erection toward the apparent vertical, at most this
                                               // (the seed: precession <= 2-3 deg/min)
  double ai_erection_tau_s = 30.0;             // proportional below the rate limit (no chatter at zero)
  double ai_tumbled_erection_rate_dpm = 15.0;  // re-erection after a tumble: 90 deg in 6 min
                                               // (FG lets a tumble decay over 300 s)
  double ai_tumble_roll_kick_deg = 90.0;       // how far the gyro topples when it tumbles: a
  double ai_tumble_pitch_kick_deg = 25.0;      // representative picture, not a measured value
  double ai_underspin_roll_deg = 40.0;         // FG: ((0.8 - spin) / 0.8)^2 x 40 deg in roll
  double ai_underspin_pitch_deg = 12.0;        //     and x 12 deg in pitch, below spin 0.8
  double ai_underspin_spin = 0.8;

  // ---- heading indicator (directional gyro) ----
  double hi_mechanical_drift_dph = 3.0;   // + clockwise; a good DG (FAA: < 3 deg in 15 min)
  double hi_stick_spin = 0.9;             // FG: below this the card is dragged by the case
  double hi_underspin_wander_dpm = 10.0;  // extra drift at spin 0, proportional to 1 - spin

  // ---- VSI ----
  double vsi_lag_s = 6.0;  // case leak time constant (FAA: 6-9 s; FG's older model: 6 s)

  // ---- magnetic compass card (second order) ----
  double compass_period_s = 8.0;  // undamped natural period of the card's swing
  double compass_damping = 0.30;  // damping ratio: about 37 % overshoot (FG's card: 0.22)

  // ---- OAT probe ----
  double oat_recovery_factor = 0.9;  // guide: 0.8-1.0
};

}  // namespace gyropanel
