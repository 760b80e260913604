#pragma once
// Frames during `rotorwake run` (case key output.frames, docs/renderer.md §Frames during a run):
// every every_deg of the march each frame entry is rendered from the in-memory Simulation —
// wake filaments, blades and disks (wake), the last revolution's C_l M² over the disk (lift),
// C_T so far (history), the first plane probe (flow) — into figures/<what>_<view>_<step>.png,
// with the camera, colour ranges and axes fixed per case so the frames of a group line up; at
// the end each group becomes figures/<what>_<view>.mp4 when ffmpeg is on PATH (else a warning
// and the PNGs stay).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "frame_case.h"
#include "message_text.h"
#include "rotorwake/solver/case.h"

namespace rotorwake::render {
class Canvas;
}
namespace rotorwake::solver {
class Simulation;
class ProbeSet;
class StateArchive;
}  // namespace rotorwake::solver

namespace rotorwake::cli {

class FrameRecorder {
 public:
  FrameRecorder();
  ~FrameRecorder();
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  // Whether the run has the data each frame needs (directivity: output.bvi; flow: a plane
  // probe); the error names output.frames[i].what and what is missing. The case loader runs the
  // same checks (ValidateOutputFrames).
  static Status Check(const solver::Case& c, const std::vector<FrameCase>& frames);

  // At the start of the march (after the trim): fixes the world scale and the colour ranges,
  // creates the canvas. No-op without frames.
  Status Open(const std::filesystem::path& run_root, const solver::Simulation& sim,
              const std::vector<FrameCase>& frames);
  // After march step `march_step` (0: the initial state): accumulates the lift and history
  // data and renders the entries due at this step.
  Status Record(const solver::Simulation& sim, long march_step, double time_s);
  // Encodes each group's PNGs into an MP4 (when ffmpeg is present).
  Status Finish();

  std::size_t frames_written() const;

  // Checkpoints: what Open fixed at the march's start (camera, colour ranges) and what Record
  // has gathered (frames written, the lift and C_T history, the probes' means). A resumed run
  // calls Open, then restores this over it.
  void VisitState(solver::StateArchive& a);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace rotorwake::cli
