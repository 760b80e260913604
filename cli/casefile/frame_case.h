#pragma once
// `output.frames` of a case file: figures rendered during a run (docs/case-files.md "output",
// docs/renderer.md). Rendering options, not physics: the loader reads them beside solver::Case,
// the frame recorder draws them.
#include <vector>

#include "figure_kind.h"

namespace rotorwake::cli {

enum class FrameView { kTop, kSide, kRear, kIso };

struct FrameCase {
  FigureKind what = FigureKind::kWake;  // one that DrawnDuringRun
  FrameView view = FrameView::kIso;
  double every_deg = 90.0;  // a multiple of Δψ; defaults to output.every_deg
};

}  // namespace rotorwake::cli
