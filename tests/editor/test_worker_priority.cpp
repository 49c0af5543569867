// The editor's long workers (bake, path-traced reference) run below the UI thread
// (app/editor/worker_priority.h): the calling thread's nice value rises by 10, the thread that
// called nothing keeps its own, and threads the worker starts (the bake's row threads,
// Embree's and the tracer's pools) inherit it.
#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "app/editor/worker_priority.h"

#ifdef __linux__
namespace {
int niceOfThisThread() { return getpriority(PRIO_PROCESS, id_t(syscall(SYS_gettid))); }
}  // namespace

TEST(WorkerPriority, AWorkerAndTheThreadsItStartsRunBelowTheUiThread) {
  const int ui = niceOfThisThread();
  int worker = ui, child = ui;
  std::thread([&] {
    eyetooth::editor::lowerThisThreadsPriority();
    worker = niceOfThisThread();
    std::thread([&] { child = niceOfThisThread(); }).join();
  }).join();
  EXPECT_EQ(worker, std::min(ui + 10, 19));
  EXPECT_EQ(child, worker) << "a thread the worker starts does not inherit its priority";
  EXPECT_EQ(niceOfThisThread(), ui) << "the calling (UI) thread was lowered too";
}
#endif
