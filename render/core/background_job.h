// One result made off the calling thread at a time, for the editor (issue 14): the UI asks
// every frame for the result of the current parameters (a generated texture, an environment
// map read from disk); while it is being made the caller keeps showing the last one, so the
// window never freezes. A request with a new key supersedes the one in flight: the older
// result is dropped when it arrives and never returned (a cancelled job never shows a stale
// result). Each request runs on its own thread; superseded ones finish in the background and
// are joined later (at the latest by the destructor).
#pragma once
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "render/core/image.h"

namespace eyetooth {

template <class T>
class BackgroundJob {
public:
  BackgroundJob() = default;
  ~BackgroundJob() {  // joins every thread (waits for jobs in flight)
    std::vector<std::unique_ptr<Slot>> all;
    {
      std::lock_guard<std::mutex> lock(mu_);
      all.swap(threads_);
      ++latest_;  // whatever is still running is superseded
    }
    for (auto& s : all) s->thread.join();
  }
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  // Starts `make` for `key` unless `key` is already the latest request: running, done and not
  // yet taken, or failed (a failure is not retried every frame: cancel() or another key first).
  void request(const std::string& key, std::function<T()> make) {
    requestStoppable(key, [make = std::move(make)](const Superseded&) { return make(); });
  }
  // What a job of several pieces asks between them: true once a newer request (or cancel())
  // has made its result one that will be dropped, so it can stop early (a new head's texture
  // files while the last head's were still being read). Any thread.
  using Superseded = std::function<bool()>;
  // As request(), for a job that takes `Superseded` (a name of its own: a lambda converts to
  // either std::function, so one overload set would be ambiguous).
  void requestStoppable(const std::string& key, std::function<T(const Superseded&)> make) {
    std::lock_guard<std::mutex> lock(mu_);
    reapFinished();
    if (key == latestKey_ && (running_ || result_ || !error_.empty())) return;
    latestKey_ = key;
    const uint64_t seq = ++latest_;
    running_ = true;
    result_.reset();
    error_.clear();
    auto slot = std::make_unique<Slot>();
    Slot* raw = slot.get();
    slot->thread = std::thread([this, seq, raw, make = std::move(make)] {
      std::optional<T> value;
      std::string err;
      const Superseded superseded = [this, seq] {
        std::lock_guard<std::mutex> lock(mu_);
        return seq != latest_;
      };
      try {
        value.emplace(make(superseded));
      } catch (const std::exception& e) {
        err = e.what();
      } catch (...) {
        err = "unknown error";
      }
      std::lock_guard<std::mutex> lock(mu_);
      if (seq == latest_) {  // a superseded job's result is dropped here
        result_ = std::move(value);
        error_ = err;
        running_ = false;
        done_.notify_all();
      }
      raw->finished = true;
    });
    threads_.push_back(std::move(slot));
  }
  // Drops the latest request: its result, running or done, is never returned, and the next
  // request starts anew even with the same key.
  void cancel() {
    std::lock_guard<std::mutex> lock(mu_);
    reapFinished();
    ++latest_;
    latestKey_.clear();
    running_ = false;
    result_.reset();
    error_.clear();
    done_.notify_all();
  }
  // Blocks until the latest request has finished (at once when none runs).
  void wait() {
    std::unique_lock<std::mutex> lock(mu_);
    done_.wait(lock, [this] { return !running_; });
  }
  // The latest request's result once it is done (returned once, then empty), else nullopt.
  // An exception thrown by `make` comes back as error() with nullopt.
  std::optional<T> take() {
    std::lock_guard<std::mutex> lock(mu_);
    reapFinished();
    std::optional<T> r = std::move(result_);
    result_.reset();
    return r;
  }
  // Whether the latest request's result is done and not yet taken.
  bool ready() const {
    std::lock_guard<std::mutex> lock(mu_);
    return result_.has_value();
  }
  // Whether the latest request is still running, and its key.
  bool pending() const {
    std::lock_guard<std::mutex> lock(mu_);
    return running_;
  }
  std::string pendingKey() const {
    std::lock_guard<std::mutex> lock(mu_);
    return running_ ? latestKey_ : "";
  }
  // The latest request's failure ("" if none).
  std::string error() const {
    std::lock_guard<std::mutex> lock(mu_);
    return error_;
  }

private:
  struct Slot {
    std::thread thread;
    bool finished = false;
  };
  void reapFinished() {  // with mu_ held
    for (auto it = threads_.begin(); it != threads_.end();) {
      if ((*it)->finished) {
        (*it)->thread.join();  // returns at once: the body has ended
        it = threads_.erase(it);
      } else {
        ++it;
      }
    }
  }

  mutable std::mutex mu_;
  std::condition_variable done_;
  std::string latestKey_;
  uint64_t latest_ = 0;         // sequence number of the latest request
  bool running_ = false;        // the latest request has not finished
  std::optional<T> result_;     // the latest request's result, until taken
  std::string error_;
  std::vector<std::unique_ptr<Slot>> threads_;
};

// The editor's generated textures (render/gl/scene.cpp).
using BackgroundImageJob = BackgroundJob<Image>;

}  // namespace eyetooth
