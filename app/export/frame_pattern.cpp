#include "app/export/frame_pattern.h"

#include <cctype>
#include <cstdio>

namespace eyetooth {

namespace {

bool parseUInt(const std::string& t, int maxValue, int& out) {
  if (t.empty() || t.size() > 9) return false;
  for (char c : t)
    if (!std::isdigit((unsigned char)c)) return false;
  const long v = std::stol(t);
  if (v > maxValue) return false;
  out = int(v);
  return true;
}

}  // namespace

std::string FramePattern::parse(const std::string& pattern) {
  *this = FramePattern();
  text_ = pattern;
  if (pattern.empty()) return "output pattern is empty";
  const std::string quoted = "output pattern '" + pattern + "'";
  std::string literal;  // the pattern with %% collapsed, up to the token
  for (size_t i = 0; i < pattern.size();) {
    const char c = pattern[i];
    if (c == '#') {
      size_t j = i;
      while (j < pattern.size() && pattern[j] == '#') ++j;
      if (hasToken_) return quoted + " has more than one frame token";
      hasToken_ = true;
      padding_ = int(j - i);
      prefix_ = literal;
      literal.clear();
      i = j;
      continue;
    }
    if (c == '%') {
      if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
        literal += '%';
        i += 2;
        continue;
      }
      size_t j = i + 1;
      while (j < pattern.size() && std::isdigit((unsigned char)pattern[j])) ++j;
      if (j >= pattern.size() || pattern[j] != 'd')
        return quoted + ": unsupported '%' sequence (use %d, %04d, #### or %% for a literal %)";
      const std::string width = pattern.substr(i + 1, j - i - 1);
      int pad = 0;
      if (!width.empty() && (!parseUInt(width, 9, pad) || pad < 1))
        return quoted + ": frame padding must be 1..9 digits";
      if (hasToken_) return quoted + " has more than one frame token";
      hasToken_ = true;
      padding_ = pad;
      prefix_ = literal;
      literal.clear();
      i = j + 1;
      continue;
    }
    literal += c;
    ++i;
  }
  if (hasToken_) suffix_ = literal;
  else prefix_ = literal;
  if (hasToken_ && padding_ > 9) return quoted + ": frame padding must be 1..9 digits";
  if (hasToken_ && suffix_.find('/') != std::string::npos)
    return quoted + ": the frame token must be in the file name, not a directory";
  return "";
}

std::string FramePattern::expand(int frame) const {
  if (!hasToken_) return prefix_;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%0*d", padding_ > 0 ? padding_ : 1, frame);
  return prefix_ + buf + suffix_;
}

std::string parseFrameCount(const std::string& s, int& out) {
  int v = 0;
  if (!parseUInt(s, kMaxFrameNumber, v) || v < 1)
    return "frame count '" + s + "': expected a whole number 1.." + std::to_string(kMaxFrameNumber);
  out = v;
  return "";
}

std::string parseFrameRange(const std::string& s, FrameRange& out) {
  const std::string err = "frame range '" + s + "': expected FIRST-LAST with 1 <= FIRST <= LAST <= " +
                          std::to_string(kMaxFrameNumber) + " (1-based, inclusive), e.g. 1-120";
  const auto dash = s.find('-');
  FrameRange r;
  if (dash == std::string::npos) {
    if (!parseUInt(s, kMaxFrameNumber, r.first)) return err;
    r.last = r.first;
  } else if (!parseUInt(s.substr(0, dash), kMaxFrameNumber, r.first) ||
             !parseUInt(s.substr(dash + 1), kMaxFrameNumber, r.last)) {
    return err;
  }
  if (r.first < 1 || r.last < r.first) return err;
  out = r;
  return "";
}

}  // namespace eyetooth
