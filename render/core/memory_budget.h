// What a render or turntable needs in memory, estimated before anything is allocated, and
// the limit it must stay under. On llvmpipe the GPU's targets live in system memory too, so
// both count against one limit (docs/TURNTABLE.md#memory).
#pragma once
#include <cstddef>
#include <string>

namespace eyetooth {

// GPU frame targets a rendered pixel (render/gl/frame_targets.cpp): linear, diffuse, specular,
// normalMaterial, composited RGBA16F (5 × 8 B), depth+stencil 32F_8 (8 B), aoRaw RGBA32UI at
// full size (16 B, the AO and its blur's guide), ao R16F (2 B), display RGBA8 (4 B).
constexpr size_t kTargetBytesPerPixel = 70;
// Raw readback of every target a rendered pixel (render/gl/readback_convert.cpp): linear,
// diffuse, specular, normalMaterial as half RGBA (4 × 8 B), display RGBA8 (4 B), depth float
// (4 B), ao half (2 B).
constexpr size_t kRawBytesPerPixel = 42;
// The converted float RGBA images of a frame a rendered pixel: beauty, display and six AOVs
// (8 × 16 B), held by a writer thread beside the raw bytes while it converts and filters.
constexpr size_t kConvertedBytesPerPixel = 128;

struct MemoryEstimate {
  size_t targetBytes = 0;    // GPU frame targets at the render size (supersample × output)
  size_t framesBytes = 0;    // the frames in flight: readback ring, writer queue, converting writers
  size_t total() const { return targetBytes + framesBytes; }
};

// renderW × renderH is the size actually rendered (output × supersample). Frames in flight:
// `ringSlots` in the PBO ring (raw bytes twice: the buffer and the copy mapped from it),
// `queued` waiting for a writer (raw bytes), `converting` held by writers (raw + converted).
// A still image: 0, 0, 1.
MemoryEstimate estimateFrameMemory(int renderW, int renderH, size_t ringSlots, size_t queued, size_t converting);

// Physical memory (the smaller of RAM and a cgroup v2 memory.max), 0 when unknown.
size_t physicalMemoryBytes();

// The limit: `override` when non-empty (--memory-limit), else $EYETOOTH_MEMORY_LIMIT, else
// 3/4 of physical memory (leaves room for the OS, the driver and the rest of the process).
// Sizes are bytes with an optional K, M, G or T suffix (binary: 1G = 2^30) or a percentage
// of physical memory ("50%"). Returns "" or a one-line error naming the bad value.
std::string memoryLimitBytes(const std::string& override, size_t& out);

// "12 GiB", "512 MiB" (one decimal below 10).
std::string formatBytes(size_t bytes);

// "" when `e` fits under `limit`, else "WHAT needs about X (targets A, frames in flight B),
// over the memory limit of L (...)".
std::string checkMemory(const std::string& what, const MemoryEstimate& e, size_t limit);

}  // namespace eyetooth
