#include "render/core/background_job.h"

namespace eyetooth {

BackgroundImageJob::~BackgroundImageJob() {
  std::vector<std::unique_ptr<Slot>> all;
  {
    std::lock_guard<std::mutex> lock(mu_);
    all.swap(threads_);
    ++latest_;  // whatever is still running is superseded
  }
  for (auto& s : all) s->thread.join();
}

void BackgroundImageJob::reapFinished() {
  for (auto it = threads_.begin(); it != threads_.end();) {
    if ((*it)->finished) {
      (*it)->thread.join();  // returns at once: the body has ended
      it = threads_.erase(it);
    } else {
      ++it;
    }
  }
}

void BackgroundImageJob::request(const std::string& key, std::function<Image()> make) {
  std::lock_guard<std::mutex> lock(mu_);
  reapFinished();
  if (key == latestKey_ && (running_ || result_)) return;
  latestKey_ = key;
  const uint64_t seq = ++latest_;
  running_ = true;
  result_.reset();
  error_.clear();
  auto slot = std::make_unique<Slot>();
  Slot* raw = slot.get();
  slot->thread = std::thread([this, seq, raw, make = std::move(make)] {
    std::optional<Image> img;
    std::string err;
    try {
      img = make();
    } catch (const std::exception& e) {
      err = e.what();
    }
    std::lock_guard<std::mutex> lock(mu_);
    if (seq == latest_) {  // a superseded job's image is dropped here
      result_ = std::move(img);
      error_ = err;
      running_ = false;
    }
    raw->finished = true;
  });
  threads_.push_back(std::move(slot));
}

std::optional<Image> BackgroundImageJob::take() {
  std::lock_guard<std::mutex> lock(mu_);
  reapFinished();
  std::optional<Image> r = std::move(result_);
  result_.reset();
  return r;
}

bool BackgroundImageJob::ready() const {
  std::lock_guard<std::mutex> lock(mu_);
  return result_.has_value();
}

bool BackgroundImageJob::pending() const {
  std::lock_guard<std::mutex> lock(mu_);
  return running_;
}

std::string BackgroundImageJob::pendingKey() const {
  std::lock_guard<std::mutex> lock(mu_);
  return running_ ? latestKey_ : "";
}

std::string BackgroundImageJob::error() const {
  std::lock_guard<std::mutex> lock(mu_);
  return error_;
}

}  // namespace eyetooth
