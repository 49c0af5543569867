// Whole-buffer deflate through libdeflate (Debian's libdeflate-dev 1.14), shared by the EXR
// encoder (render/core/exr_zip.h) and the PNG writer (render/core/png_codec.h). Its levels run
// 0 (stored) .. 12 (smallest); at the same output size it is ~1.7-2.5x faster than zlib
// (docs/PERFORMANCE.md).
#pragma once

struct libdeflate_compressor;

namespace eyetooth {

// This thread's compressor for `level` (0..12), allocated on its first use and kept until the
// thread ends (one costs ~0.5 MB of tables). Throws std::runtime_error for another level or
// when libdeflate cannot allocate it; `what` names the caller in the message.
libdeflate_compressor* deflateCompressorFor(int level, const char* what);

}  // namespace eyetooth
