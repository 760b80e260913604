#pragma once
// Coaxial rotor pairs for the torque-balance tests (seed §3.3): two copies of one rotor on a
// common shaft axis, the upper turning counter-clockwise and the lower clockwise (seen from
// above), h = spacing_over_radius · R apart, symmetric about the CG.
#include "rotor_cases.h"

namespace rotorwake::solver::testing {

// `single` is a one-rotor case (rotor_cases.h); its rotor and controls are copied.
inline Case CoaxialCase(const Case& single, double spacing_over_radius) {
  Case c = single;
  c.rotors.resize(1);
  c.controls.resize(1);
  const double half_m = 0.5 * spacing_over_radius * single.rotors[0].radius_m;
  c.rotors[0].name = "upper";
  c.rotors[0].rotation = Rotation::kCcw;
  c.rotors[0].hub_m = {0.0, 0.0, -half_m};  // body z is down
  c.controls[0].rotor = "upper";
  c.rotors.push_back(c.rotors[0]);
  c.controls.push_back(c.controls[0]);
  c.rotors[1].name = "lower";
  c.rotors[1].rotation = Rotation::kCw;
  c.rotors[1].hub_m = {0.0, 0.0, half_m};
  c.controls[1].rotor = "lower";
  return c;
}

}  // namespace rotorwake::solver::testing
