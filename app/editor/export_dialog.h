// The editor's turntable export dialog (issue 7): the same TurntableExporter as
// `eyetooth turntable`, stepped one frame per UI frame so the editor stays live,
// with a progress bar and cancel. Settings and progress are plain data in
// EditorState::exportJob (scripts drive them: `export`, `wait-export`); the
// exporter and its Renderer live here with the other GL resources.
#pragma once

namespace eyetooth {
class ShaderLibrary;
}

namespace eyetooth::editor {

struct EditorState;

// The answer to "a file already exists" (ExportJob::existing).
enum class ExportAnswer { Overwrite, Resume, Cancel };
void answerExportQuestion(EditorState& s, ExportAnswer a);

// Starts a requested export, advances a running one by one frame, finishes it.
void updateExport(EditorState& s, ShaderLibrary& shaders);
// The dialog window (File > Export Turntable...).
void drawExportDialog(EditorState& s);
// Cancels and destroys a running export; call before the GL context goes away.
void shutdownExport();

}  // namespace eyetooth::editor
