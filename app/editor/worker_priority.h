// The editor's long background workers (a bake, the path-traced reference) run below the UI
// thread, which must stay interactive on two cores (issue 14: no freeze over 100 ms). Their
// pool threads, created from the worker, inherit the nice value (Linux keeps it per thread).
#pragma once

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace eyetooth::editor {

// Nice +10 for the calling thread (CFS then gives it about a tenth of a core another thread
// wants); a no-op elsewhere.
inline void lowerThisThreadsPriority() {
#ifdef __linux__
  setpriority(PRIO_PROCESS, id_t(syscall(SYS_gettid)), 10);
#endif
}

}  // namespace eyetooth::editor
