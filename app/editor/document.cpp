#include "app/editor/document.h"

#include <filesystem>

#include <stdexcept>

#include "render/core/preset.h"

namespace eyetooth::editor {

void Document::commit() {
  if (inGesture_ || look_ == committed_) return;
  history_.record(committed_);
  committed_ = look_;
}

void Document::applyEdit(P id, const ParamValue& value) {
  look_[id] = value;
  commit();
}

void Document::applyLook(const Look& look) {
  look_ = look;
  commit();
}

void Document::amend(const Look& look, bool staysClean) {
  const bool clean = !dirty();
  look_ = committed_ = look;
  if (clean && staysClean) saved_ = look;
}

void Document::revertFailedEdit(const Look& fixed) {
  inGesture_ = false;
  look_ = committed_ = fixed;
  if (const Look* before = history_.lastStep(); before && *before == fixed) history_.dropLastStep();
}

void Document::resetParam(P id) {
  look_.reset(id);
  commit();
}

void Document::resetGroup(const std::string& group) {
  look_.resetGroup(group);
  commit();
}

void Document::endGesture() {
  inGesture_ = false;
  commit();
}

bool Document::undo() {
  endGesture();
  if (!history_.undo(look_)) return false;
  committed_ = look_;
  return true;
}

bool Document::redo() {
  endGesture();
  if (!history_.redo(look_)) return false;
  committed_ = look_;
  return true;
}

void Document::open(const std::string& path) {
  Look loaded;
  loadPresetFile(path, loaded);  // throws, leaving `loaded` and *this untouched
  reset(loaded, path);
}

void Document::save(const std::string& path) {
  const std::string target = path.empty() ? path_ : path;
  if (target.empty()) throw std::runtime_error("no file name to save to");
  endGesture();
  savePresetFile(target, look_);
  // The document now lives in the target's folder: its relative paths are rebased as the file's were.
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(target, ec);
  if (!ec) look_ = committed_ = rebaseLookPaths(look_, abs.parent_path().string());
  path_ = target;
  saved_ = look_;
}

void Document::reset(const Look& look, const std::string& path) {
  look_ = saved_ = committed_ = look;
  path_ = path;
  history_.clear();
  inGesture_ = false;
}

}  // namespace eyetooth::editor
