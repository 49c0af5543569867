#include "render/core/memory_budget.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>

namespace eyetooth {

MemoryEstimate estimateFrameMemory(int renderW, int renderH, size_t ringSlots, size_t queued, size_t converting) {
  const size_t px = size_t(std::max(renderW, 0)) * size_t(std::max(renderH, 0));
  MemoryEstimate e;
  e.targetBytes = px * kTargetBytesPerPixel;
  e.framesBytes = px * (ringSlots * 2 * kRawBytesPerPixel + queued * kRawBytesPerPixel +
                        converting * (kRawBytesPerPixel + kConvertedBytesPerPixel));
  return e;
}

size_t physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  size_t bytes = pages > 0 && page > 0 ? size_t(pages) * size_t(page) : 0;
  std::ifstream cg("/sys/fs/cgroup/memory.max");  // "max" or a byte count
  unsigned long long limit = 0;
  if (cg >> limit && limit > 0 && (bytes == 0 || limit < bytes)) bytes = size_t(limit);
  return bytes;
}

namespace {

std::string parseSize(const std::string& text, size_t physical, size_t& out) {
  const std::string bad = "memory limit '" + text + "': expected bytes with an optional K, M, G or T suffix, or N%";
  if (text.empty() || !std::isdigit((unsigned char)text[0])) return bad;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  const std::string unit = end;
  double scale = 1.0;
  if (unit == "%") {
    if (physical == 0) return "memory limit '" + text + "': physical memory is unknown, give a size";
    if (!(v > 0.0 && v <= 100.0)) return "memory limit '" + text + "': a percentage must be in (0, 100]";
    out = size_t(double(physical) * v / 100.0);
    return "";
  }
  if (unit.empty() || unit == "B") scale = 1.0;
  else if (unit == "K" || unit == "KiB") scale = 1024.0;
  else if (unit == "M" || unit == "MiB") scale = 1024.0 * 1024.0;
  else if (unit == "G" || unit == "GiB") scale = 1024.0 * 1024.0 * 1024.0;
  else if (unit == "T" || unit == "TiB") scale = 1024.0 * 1024.0 * 1024.0 * 1024.0;
  else return bad;
  const double bytes = v * scale;
  // Compared in double before the cast: a size_t conversion of a larger value is undefined.
  if (!(bytes >= 1.0) || bytes >= double(std::numeric_limits<size_t>::max()) / 2) return bad;
  out = size_t(bytes);
  return "";
}

}  // namespace

std::string memoryLimitBytes(const std::string& override, size_t& out) {
  const size_t physical = physicalMemoryBytes();
  if (!override.empty()) return parseSize(override, physical, out);
  if (const char* e = std::getenv("EYETOOTH_MEMORY_LIMIT"); e && *e) {
    if (auto err = parseSize(e, physical, out); !err.empty()) return "EYETOOTH_MEMORY_LIMIT: " + err;
    return "";
  }
  out = physical > 0 ? physical / 4 * 3 : std::numeric_limits<size_t>::max();
  return "";
}

std::string formatBytes(size_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  double v = double(bytes);
  int u = 0;
  while (v >= 1024.0 && u < 4) {
    v /= 1024.0;
    ++u;
  }
  char buf[32];
  if (u == 0) std::snprintf(buf, sizeof buf, "%zu B", bytes);
  else std::snprintf(buf, sizeof buf, v < 10.0 ? "%.1f %s" : "%.0f %s", v, units[u]);
  return buf;
}

std::string checkMemory(const std::string& what, const MemoryEstimate& e, size_t limit) {
  if (e.total() <= limit) return "";
  const size_t physical = physicalMemoryBytes();
  return what + " needs about " + formatBytes(e.total()) + " (GPU targets " + formatBytes(e.targetBytes) +
         ", frames in flight " + formatBytes(e.framesBytes) + "), over the memory limit of " + formatBytes(limit) +
         (physical ? " (physical memory " + formatBytes(physical) + ")" : std::string()) +
         "; use a smaller size or supersample, or raise the limit with --memory-limit or EYETOOTH_MEMORY_LIMIT";
}

}  // namespace eyetooth
