// Transparent huge pages for malloc (issue 14). See huge_pages.cpp.
#pragma once

namespace eyetooth {

// Re-executes this process once with glibc.malloc.hugetlb=1 added to GLIBC_TUNABLES, when it is
// not there yet; returns (and the process goes on as it is) when it is, when
// EYETOOTH_HUGE_PAGES=0, with a glibc older than 2.35 or when the exec fails.
void reexecWithHugePages(char** argv);
// Whether this process runs with the tunable (what `render --verbose` reports).
bool hugePagesOn();

}  // namespace eyetooth
