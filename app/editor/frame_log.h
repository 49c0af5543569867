// The editor's frame times, for measuring freezes (issue 14: the window never freezes longer
// than 100 ms). `eyetooth edit --frame-log FILE` records every frame's duration (from the end of
// waiting for events to the buffer swap, in ms) under the current mark (the script's `mark NAME`
// action; "start" before the first) and writes a JSON summary when the editor exits:
//   {"frames": N, "freeze_ms": 100, "marks": [{"mark", "frames", "mean_ms", "p95_ms", "max_ms",
//    "over_freeze", "moving_frames", "moving_mean_ms", "moving_p95_ms"}...],
//    "longest": [{"mark", "frame", "ms"}...]}
// "moving_*": the frames that drew an interaction frame (a slider or the camera moving:
// render/core/interaction.h), the ones the 30 fps target is about; the mark's other frames are
// those of a drag that drew none (an orbit's press, whose camera moves after the frame is
// drawn; the release) and the refined frame's steps after it. Absent with none.
// GL-free: the CPU tests drive it with made-up durations.
#pragma once
#include <string>
#include <vector>

namespace eyetooth::editor {

class FrameLog {
public:
  static constexpr double kFreezeMs = 100.0;  // a frame longer than this is a freeze (issue 14)
  static constexpr size_t kLongest = 10;      // frames listed in "longest"

  // Frames recorded from now on count under `name` (marks may repeat: their frames add up).
  void mark(const std::string& name);
  // `moving`: the frame drew an interaction frame.
  void record(double ms, bool moving = false);
  size_t frames() const { return frames_.size(); }
  double maxMs() const;
  // The summary above, as pretty-printed JSON.
  std::string toJson() const;

private:
  struct Frame { double ms; size_t mark; bool moving; };
  std::vector<std::string> marks_{"start"};
  size_t current_ = 0;
  std::vector<Frame> frames_;
};

}  // namespace eyetooth::editor
