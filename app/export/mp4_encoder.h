// MP4 from a frame sequence with ffmpeg (libx264, Rec.709 tagged): for `turntable --mp4` and
// `turntable --merge --mp4`. ffmpeg runs without a shell and writes into the one atomic-write
// helper's temporary through fd 3, so the final name only ever holds a whole file.
#pragma once
#include <string>
#include <vector>

#include "app/export/frame_pattern.h"

namespace eyetooth {

// The ffmpeg executable on PATH, or "".
std::string findFfmpeg();

// The pattern as ffmpeg's image2 demuxer reads it: printf %0Nd, literal '%' doubled.
std::string ffmpegPattern(const FramePattern& p);

// Encodes frames range.first..range.last of `frames` (PNG/JPEG) at `fps` into `mp4Path`.
// Throws std::runtime_error naming the file when ffmpeg fails.
void encodeMp4(const std::string& ffmpeg, const FramePattern& frames, const FrameRange& range, double fps,
               const std::string& mp4Path);

// Runs argv without a shell; returns the exit status (or 128 + signal; -1 when it could not
// start). `fd3`, when given, is the child's file descriptor 3 (what it writes as /dev/fd/3).
int runProcess(const std::vector<std::string>& argv, int fd3 = -1);

}  // namespace eyetooth
