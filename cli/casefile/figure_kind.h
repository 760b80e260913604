#pragma once
// The figures rotorwake draws, one table for every place that names them: `render --what`,
// `output.frames[].what` (drawn during a run) and the gallery manifest's `what`
// (docs/renderer.md). Names: EnumNames<FigureKind> in case_enums.h.
namespace rotorwake::cli {

enum class FigureKind { kWake, kLift, kDirectivity, kFlow, kHistory, kIdentify, kProfile };

// Drawn from a live simulation by the frame recorder (output.frames): everything but the
// identified-model fit and the probe profile, which need the finished run's files.
constexpr bool DrawnDuringRun(FigureKind k) {
  return k != FigureKind::kIdentify && k != FigureKind::kProfile;
}
// Picks a snapshot (or a revolution of loads) with --rev / the gallery's `rev`.
constexpr bool ChosenByRevolution(FigureKind k) {
  return k == FigureKind::kWake || k == FigureKind::kLift || k == FigureKind::kDirectivity;
}
// In the gallery: every figure of a run; the identification fit needs `rotorwake identify`
// first, which the gallery does not run.
constexpr bool InGallery(FigureKind k) { return k != FigureKind::kIdentify; }

}  // namespace rotorwake::cli
