// One image made off the calling thread at a time, for the editor (issue 14): the UI asks
// every frame for the image of the current parameters; while it is being made the caller
// keeps showing the last one, so the window never freezes on texture generation. A request
// with a new key supersedes the one in flight: the older result is dropped when it arrives
// and never returned (a cancelled job never shows a stale result). Each request runs on its
// own thread; superseded ones finish in the background and are joined later.
#pragma once
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "render/core/image.h"

namespace eyetooth {

class BackgroundImageJob {
public:
  BackgroundImageJob() = default;
  ~BackgroundImageJob();  // joins every thread (waits for jobs in flight)
  BackgroundImageJob(const BackgroundImageJob&) = delete;
  BackgroundImageJob& operator=(const BackgroundImageJob&) = delete;

  // Starts `make` for `key` unless `key` is already the latest request.
  void request(const std::string& key, std::function<Image()> make);
  // The latest request's image once it is done (returned once, then empty), else nullopt.
  // An exception thrown by `make` comes back as error() with nullopt.
  std::optional<Image> take();
  // Whether the latest request's image is done and not yet taken.
  bool ready() const;
  // Whether the latest request is still running, and its key.
  bool pending() const;
  std::string pendingKey() const;
  // The latest request's failure ("" if none).
  std::string error() const;

private:
  struct Slot {
    std::thread thread;
    bool finished = false;
  };
  void reapFinished();  // with mu_ held

  mutable std::mutex mu_;
  std::string latestKey_;
  uint64_t latest_ = 0;               // sequence number of the latest request
  bool running_ = false;              // the latest request has not finished
  std::optional<Image> result_;       // the latest request's image, until taken
  std::string error_;
  std::vector<std::unique_ptr<Slot>> threads_;
};

}  // namespace eyetooth
