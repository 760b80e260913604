// The thrust trim converges on its default settings across the envelope users fly (seed §2.6,
// eqs. 2.83–2.86; docs/rotor-coupling.md "Trim"): the UH-60-like rotor in hover, level flight at
// μ = 0.3 and descents of 4° and 8° at μ = 0.1, and the seed's 3-bladed ground-effect rotor in
// hover out of ground effect, all on the coarse Δψ = Δζ = 10° grid (level flight at μ = 0.1 and
// 0.2: rotor_forward_flight_validation_test.cc; Δψ = 5°: trim_envelope_slow_test.cc). Each
// converges within its tolerance (1e-5 on C_T, 0.01° on β1) or twice the measured scatter of its
// mean, whichever is larger (thrust_trim_check.h); the iterations are printed.
#include <gtest/gtest.h>

#include "rotor_cases.h"
#include "thrust_trim_check.h"

namespace rotorwake::solver {
namespace {

using testing::EnvelopePoint;

class TrimEnvelope : public ::testing::TestWithParam<EnvelopePoint> {};

TEST_P(TrimEnvelope, ConvergesOnTheDefaultTrimSettings) {
  testing::ExpectEnvelopePointTrims(GetParam());
}

Case Uh60() { return testing::Uh60Case(10.0); }
Case GroundEffectRotor() { return testing::SeedGroundEffectRotor(10.0); }

INSTANTIATE_TEST_SUITE_P(Dpsi10, TrimEnvelope,
                         ::testing::Values(EnvelopePoint{"uh60_hover", Uh60, 0.0, 0.0},
                                           EnvelopePoint{"uh60_mu01_descent4", Uh60, 0.1, 4.0},
                                           EnvelopePoint{"uh60_mu01_descent8", Uh60, 0.1, 8.0},
                                           EnvelopePoint{"uh60_mu03", Uh60, 0.3, 0.0},
                                           EnvelopePoint{"three_blade_hover", GroundEffectRotor,
                                                         0.0, 0.0}),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace rotorwake::solver
