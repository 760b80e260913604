// Marches a small 3-blade hover rotor one revolution through the installed rotorwake::solver and
// prints its thrust coefficient; exits 1 if the simulation cannot be built or a step fails.
#include <cstdio>
#include <optional>
#include <string>

#include "rotorwake/solver/simulation.h"

int main() {
  using namespace rotorwake::solver;
  Case c;
  c.name = "consumer";
  RotorCase r;
  r.name = "main";
  r.blades = 3;
  r.radius_m = 1.0;
  r.chord_m = 0.08;
  r.omega_rad_s = 50.0;
  c.rotors.push_back(r);
  RotorControlsCase controls;
  controls.rotor = "main";
  controls.collective_deg.base = 6.0;
  c.controls.push_back(controls);
  c.numerics.dpsi_deg = c.numerics.dzeta_deg = 15.0;
  c.numerics.wake_turns = 2.0;
  c.numerics.spanwise_panels = 8;
  std::string error;
  std::optional<Simulation> sim = Simulation::Create(c, &error);
  if (!sim) {
    std::fprintf(stderr, "cannot create the simulation: %s\n", error.c_str());
    return 1;
  }
  for (int s = 0; s < sim->steps_per_revolution(); ++s) {
    const rotorwake::Status st = sim->Step();
    if (!st.ok()) {
      std::fprintf(stderr, "step failed: %s\n", st.message().c_str());
      return 1;
    }
  }
  std::printf("C_T %.6f\n", sim->rotors()[0].loads.ct);
  return sim->rotors()[0].loads.ct > 0.0 ? 0 : 1;
}
