#include "app/editor/look_history.h"

#include <utility>

namespace eyetooth::editor {

void LookHistory::record(const Look& before) {
  undo_.push_back(before);
  if (undo_.size() > maxSteps_) undo_.erase(undo_.begin());
  redo_.clear();
}

bool LookHistory::undo(Look& current) {
  if (undo_.empty()) return false;
  redo_.push_back(std::move(current));
  current = std::move(undo_.back());
  undo_.pop_back();
  return true;
}

bool LookHistory::redo(Look& current) {
  if (redo_.empty()) return false;
  undo_.push_back(std::move(current));
  current = std::move(redo_.back());
  redo_.pop_back();
  return true;
}

void LookHistory::clear() {
  undo_.clear();
  redo_.clear();
}

}  // namespace eyetooth::editor
