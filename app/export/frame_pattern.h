// Frame-numbered file names and frame ranges for sequence exports.
//   "out/frame_####.exr"  any run of '#': the frame number zero-padded to the run's length
//   "out/frame_%04d.exr"  printf style: %d (no padding) or %0Nd / %Nd (padded to N, 1..9)
// A pattern holds at most one frame token; "%%" is a literal '%'. Numbers wider than the
// padding are written in full (frame 12345 of "####" -> "12345"), as printf does.
#pragma once
#include <string>

namespace eyetooth {

class FramePattern {
public:
  // Parses `pattern`; returns "" or a one-line error naming the pattern.
  std::string parse(const std::string& pattern);
  bool hasToken() const { return hasToken_; }
  int padding() const { return padding_; }  // 0: no padding (%d)
  const std::string& text() const { return text_; }
  // The file name of frame `frame` (>= 0). Without a token: the pattern itself.
  std::string expand(int frame) const;
  // The pattern with its token removed (for names derived from it, e.g. the manifest).
  std::string prefix() const { return prefix_; }
  std::string suffix() const { return suffix_; }

private:
  std::string text_, prefix_, suffix_;
  bool hasToken_ = false;
  int padding_ = 0;
};

// Largest frame number accepted anywhere (keeps names and loops sane).
constexpr int kMaxFrameNumber = 1000000;

// An inclusive, 1-based frame range "A-B" (or a single frame "A").
struct FrameRange {
  int first = 1, last = 1;
  int count() const { return last - first + 1; }
};
// Parses "A-B" / "A" with 1 <= A <= B <= kMaxFrameNumber; returns "" or an error.
std::string parseFrameRange(const std::string& s, FrameRange& out);
// Parses a positive frame count 1..kMaxFrameNumber; returns "" or an error.
std::string parseFrameCount(const std::string& s, int& out);

}  // namespace eyetooth
