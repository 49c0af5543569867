// Undo/redo as a history of Look snapshots. Looks are small value types
// (~40 parameters), so whole snapshots are simpler and safer than diffs.
#pragma once
#include <cstddef>
#include <vector>

#include "render/core/params.h"

namespace eyetooth::editor {

class LookHistory {
public:
  explicit LookHistory(size_t maxSteps = 512) : maxSteps_(maxSteps) {}

  // Records one step: `before` is the look as it was before the edit.
  // Clears the redo side. The oldest step is dropped past maxSteps.
  void record(const Look& before);
  // Replaces `current` with the previous look; false when there is none.
  bool undo(Look& current);
  bool redo(Look& current);
  bool canUndo() const { return !undo_.empty(); }
  // The look the next undo returns to (null when none), and dropping it: an edit
  // that is taken back as if it never happened (a mesh that failed to load).
  const Look* lastStep() const { return undo_.empty() ? nullptr : &undo_.back(); }
  void dropLastStep() {
    if (!undo_.empty()) undo_.pop_back();
  }
  bool canRedo() const { return !redo_.empty(); }
  size_t undoSteps() const { return undo_.size(); }
  size_t redoSteps() const { return redo_.size(); }
  void clear();

private:
  size_t maxSteps_;
  std::vector<Look> undo_, redo_;
};

}  // namespace eyetooth::editor
