// glibc 2.35+ can back malloc's memory with transparent huge pages (madvise(MADV_HUGEPAGE) on
// its heaps and mmapped chunks: glibc.malloc.hugetlb=1), but reads the tunable only at process
// start. Rendering allocates hundreds of MB that are touched once (llvmpipe zero-fills every
// texture, shadow map and frame target; images are decoded, converted and encoded), and on the
// project's VM a 4 KB page fault is expensive: page faults and memset were a third of a
// 1280x720 still's CPU. With 2 MB pages the still went 1.55 -> 1.28 s and a 6-frame turntable
// 5.7 -> 4.8 s (docs/PERFORMANCE.md). The exec replaces the process image (same pid, same open
// files), so callers see one process; it costs one more dynamic link, about 10 ms.
#include "app/huge_pages.h"

#include <gnu/libc-version.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace eyetooth {

namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb=1";

bool glibcHasHugeTlbTunable() {
  int major = 0, minor = 0;
  if (std::sscanf(gnu_get_libc_version(), "%d.%d", &major, &minor) != 2) return false;
  return major > 2 || (major == 2 && minor >= 35);
}

}  // namespace

void reexecWithHugePages(char** argv) {
  if (const char* opt = std::getenv("EYETOOTH_HUGE_PAGES"); opt && std::strcmp(opt, "0") == 0) return;
  const char* old = std::getenv("GLIBC_TUNABLES");
  if (old && std::strstr(old, "glibc.malloc.hugetlb")) return;  // the re-executed process, or the user's choice
  if (!glibcHasHugeTlbTunable()) return;
  const std::string tunables = old && *old ? std::string(old) + ":" + kTunable : std::string(kTunable);
  if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  std::fflush(nullptr);
  execv("/proc/self/exe", argv);
  // The exec failed (no /proc, a sandbox): go on without huge pages, and leave the environment
  // as it was for the children this process starts.
  if (old) setenv("GLIBC_TUNABLES", old, 1);
  else unsetenv("GLIBC_TUNABLES");
}

bool hugePagesOn() {
  const char* t = std::getenv("GLIBC_TUNABLES");
  return t && std::strstr(t, kTunable) != nullptr;
}

}  // namespace eyetooth
