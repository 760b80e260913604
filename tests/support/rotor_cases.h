#pragma once
// Cases shared by the rotor tests, built in code so a test states every number it depends on.
#include <numbers>
#include <string>

#include "rotorwake/solver/case.h"

namespace rotorwake::solver::testing {

// One rotor named "main" with zero controls on a Δψ = Δζ grid, every numerical and physical model
// key at its default (the core r_c0 follows the grid: solver::InitialCoreRadiusChords).
inline Case SingleRotorCase(const RotorCase& rotor, double dpsi_deg, double wake_turns) {
  Case c;
  c.name = "test";
  c.rotors.push_back(rotor);
  c.rotors.back().name = "main";
  RotorControlsCase controls;
  controls.rotor = "main";
  c.controls.push_back(controls);
  c.numerics.dpsi_deg = dpsi_deg;
  c.numerics.dzeta_deg = dpsi_deg;
  c.numerics.wake_turns = wake_turns;
  return c;
}

// UH-60A-like main rotor (public UH-60A data): 4 blades, R = 8.18 m, c = 0.527 m,
// Ω = 27 rad/s (ΩR = 220.9 m/s), −16° equivalent linear twist, e = 0.047, γ = 8.2; 3 wake turns
// keep a revolution at Δψ = 10° well under a second on 2 cores.
inline Case Uh60Case(double dpsi_deg = 10.0) {
  RotorCase r;
  r.blades = 4;
  r.radius_m = 8.18;
  r.chord_m = 0.527;
  r.root_cutout = 0.19;
  r.twist_deg = -16.0;
  r.omega_rad_s = 27.0;
  r.hinge_offset = 0.047;
  r.lock_number = 8.2;
  r.flap_frequency = 1.036;
  return SingleRotorCase(r, dpsi_deg, 3.0);
}

// The 3-bladed rotor of the seed's ground-effect study (§3.2.1: σ = 0.075, −13° twist) on
// R = 1 m, ΩR = 100 m/s; Lock number 6 (our choice), root cut-out 0.15 R.
inline Case SeedGroundEffectRotor(double dpsi_deg = 10.0, double wake_turns = 4.0) {
  RotorCase r;
  r.blades = 3;
  r.radius_m = 1.0;
  r.chord_m = 0.075 * std::numbers::pi / 3.0;
  r.root_cutout = 0.15;
  r.twist_deg = -13.0;
  r.omega_rad_s = 100.0;
  r.lock_number = 6.0;
  return SingleRotorCase(r, dpsi_deg, wake_turns);
}

// Caradonna & Tung's hover rotor (1981): 2 untwisted rectangular NACA 0012 blades, R = 1.143 m,
// c = 0.1905 m (aspect ratio 6), root cut-out 0.1 R (our choice: their blades start near the
// hub), 1250 rpm (ΩR = 149.6 m/s, tip Mach 0.44). Their blades were stiff: a flap frequency of
// 3/rev, the stiffest the model takes, keeps the coning below half a degree.
inline Case CaradonnaTungCase(double dpsi_deg = 5.0, double wake_turns = 4.0) {
  RotorCase r;
  r.blades = 2;
  r.radius_m = 1.143;
  r.chord_m = 0.1905;
  r.root_cutout = 0.1;
  r.omega_rad_s = 1250.0 * 2.0 * std::numbers::pi / 60.0;
  r.flap_frequency = 3.0;
  return SingleRotorCase(r, dpsi_deg, wake_turns);
}

// 3 blades, R = 1 m, c = 0.08 m, ΩR = 50 m/s (tip Mach 0.147), untwisted, 6° collective, 8
// panels, Δψ = 15°, 2 wake turns: a march step takes about a millisecond.
inline Case SmallRotor() {
  RotorCase r;
  r.blades = 3;
  r.radius_m = 1.0;
  r.chord_m = 0.08;
  r.root_cutout = 0.2;
  r.omega_rad_s = 50.0;
  Case c = SingleRotorCase(r, 15.0, 2.0);
  c.controls[0].collective_deg.base = 6.0;
  c.numerics.spanwise_panels = 8;
  return c;
}

}  // namespace rotorwake::solver::testing
