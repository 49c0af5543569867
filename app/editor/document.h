// The edited look and its file: every edit, from a widget, the viewport's
// camera controls or an action script, goes through applyEdit()/beginGesture()/
// endGesture(), so each one is exactly one undo step.
#pragma once
#include <string>

#include "app/editor/look_history.h"
#include "render/core/params.h"

namespace eyetooth::editor {

class Document {
public:
  const Look& look() const { return look_; }
  const std::string& path() const { return path_; }  // "" until saved or opened
  bool dirty() const { return look_ != saved_; }
  const LookHistory& history() const { return history_; }

  // Sets one parameter. Outside a gesture this is one undo step; inside one
  // (a drag in progress) the step is recorded when the gesture ends.
  void applyEdit(P id, const ParamValue& value);
  // Replaces the whole look (camera controls, group reset, drops) as one edit.
  void applyLook(const Look& look);
  // Changes the look as part of the last undo step (the camera framing a mesh just
  // opened): no new step. `staysClean`: a document without unsaved changes keeps none.
  void amend(const Look& look, bool staysClean = false);
  // Takes back an edit whose scene could not be built: the look becomes `fixed` (the
  // failing edit with the scene parameters it changed restored). When that is the look
  // before the edit, the edit's undo step is dropped, as if it had never been made.
  void revertFailedEdit(const Look& fixed);
  void resetParam(P id);
  void resetGroup(const std::string& group);

  // A drag: call beginGesture() when the widget is activated and endGesture()
  // when it is deactivated. The edits in between make one undo step.
  void beginGesture() { inGesture_ = true; }
  void endGesture();
  bool inGesture() const { return inGesture_; }

  bool undo();
  bool redo();

  // Loads a preset file. On error throws std::runtime_error (one line per
  // problem) and leaves the document untouched. Clears the history.
  void open(const std::string& path);
  // Saves atomically to `path` ("" = the current path); throws on error.
  void save(const std::string& path = "");
  // A new document (defaults or the given look), untitled unless `path`.
  void reset(const Look& look = Look(), const std::string& path = "");

private:
  void commit();
  Look look_, saved_, committed_;  // committed_: the look at the last undo step
  std::string path_;
  LookHistory history_;
  bool inGesture_ = false;
};

}  // namespace eyetooth::editor
