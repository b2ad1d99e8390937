#pragma once
// The frames a Tune dock sweep is scored on: the frame on screen, the frames of the source, or the
// frames the labeling session has scored, with the truth the workbench shows for them (the labels being
// edited for the frame on screen, the labels root's when one is open, else the source's own).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lidarbench/tune/sweep.h"

namespace lb {

struct TuneFrameRequest {
  std::string source;  // SOURCE string, as the pipeline opened it
  SourceOptions options;
  bool live = false;
  // The frame on screen with its labels; `onScreenOnly` sweeps just it.
  std::shared_ptr<const Frame> onScreen;
  std::optional<FrameLabels> onScreenTruth;
  std::optional<SensorSetup> onScreenSensor;  // the pipeline's, for a live source
  bool onScreenOnly = false;
  std::vector<int64_t> indices;  // frames to read (ascending); empty with !onScreenOnly: all, up to `limit`
  int64_t limit = 0;             // frames of an unbounded source (0: refuse one)
  std::string labelsDir;         // a labeled dataset root ("" = the source's own truth)
  std::vector<std::string> roi;  // --roi specs
  ChannelSegment segment;
};

// Reads the frames (on the worker thread). Throws lb::Error naming the source or frame: a live source
// for more than the frame on screen, an unbounded source without a limit, a frame without labels.
tune::SweepFrames loadTuneFrames(const TuneFrameRequest& request);

}  // namespace lb
