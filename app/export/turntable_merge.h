// Render-farm turntables: one sequence split over many tasks (`turntable --range A-B` or
// `--task K --frames-per-task C`), each writing its frames and a manifest fragment
// (`frame.manifest.0031-0060.json`), then `eyetooth turntable --merge DIR` checks the
// fragments against each other and the frames on disk and writes the whole manifest, as one
// run would have. docs/TURNTABLE.md "Render farms". No GL: runs anywhere the files are.
#pragma once
#include <string>
#include <vector>

#include "app/export/frame_pattern.h"

namespace eyetooth {

struct MergeResult {
  std::string manifestPath;            // the whole manifest written
  std::vector<std::string> fragments;  // what it was merged from, in frame order
  int frames = 0;                      // N of the sequence
  FrameRange range;                    // frames the fragments hold (1..N, or more)
  std::vector<std::string> outputs;    // the frame patterns, as the tasks wrote them
  double fps = 24.0;
  std::vector<std::string> warnings;   // e.g. tasks on different GL renderers
};

// `where`: a folder holding the fragments of one sequence, or the whole manifest's path
// ("out/frame.manifest.json": its fragments are "out/frame.manifest.*-*.json").
// `manifestOut`: "" = beside the fragments. Refuses (one line naming the file, frame or
// setting) when fragments disagree on the settings, one is not complete, frames are missing
// or a frame file is absent, truncated or of the wrong size or channels.
// Returns "" or the error; nothing is written on an error.
std::string mergeTurntableFragments(const std::string& where, const std::string& manifestOut, MergeResult& out);

}  // namespace eyetooth
