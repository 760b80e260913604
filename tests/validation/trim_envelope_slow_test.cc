// The thrust trim on its default settings on the finer Δψ = Δζ = 5° grid (the coarse envelope:
// trim_envelope_validation_test.cc): the UH-60-like rotor in hover and in the seed's chapter-4
// BVI condition, a 6° descent at μ = 0.1 (gallery/resolution-study.yaml's flight at C_T = 0.008).
// Tolerances as there (thrust_trim_check.h). Label `slow`: minutes per point.
#include <gtest/gtest.h>

#include "rotor_cases.h"
#include "thrust_trim_check.h"

namespace rotorwake::solver {
namespace {

using testing::EnvelopePoint;

class TrimEnvelopeFine : public ::testing::TestWithParam<EnvelopePoint> {};

TEST_P(TrimEnvelopeFine, ConvergesOnTheDefaultTrimSettings) {
  testing::ExpectEnvelopePointTrims(GetParam());
}

Case Uh60Fine() { return testing::Uh60Case(5.0); }

INSTANTIATE_TEST_SUITE_P(Dpsi5, TrimEnvelopeFine,
                         ::testing::Values(EnvelopePoint{"uh60_hover", Uh60Fine, 0.0, 0.0},
                                           EnvelopePoint{"uh60_mu01_descent6", Uh60Fine, 0.1, 6.0}),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace rotorwake::solver
