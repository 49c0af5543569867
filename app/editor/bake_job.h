// The editor's Virtual Light Stage bake (docs/VIRTUAL_LIGHT_STAGE.md): the Parts panel's Bake
// button starts it, a worker thread bakes a snapshot of the look (render/offline/light_stage.h)
// into the bake cache, the UI shows progress and can cancel, and when the bake lands the scene
// (whose key includes the cache's manifest) picks the maps up with bake.use. Never blocks the UI:
// stepBakeJob() only reads atomics and, once, joins a finished thread.
#pragma once
#include <string>
#include <vector>

#include "render/core/params.h"

namespace eyetooth::editor {

struct BakeJob {
  std::vector<std::string> parts;   // part names or model names, as `eyetooth bake --part`
  bool start = false, cancel = false;  // requests (the button, scripts)
  bool running = false;
  double fraction = 0.0;            // of all the job's parts
  double raysPerSecond = 0.0, etaS = -1.0;
  std::string currentPart;
  std::string status;               // the last result, one line
  bool statusIsError = false;
  std::string outputDir;            // where the maps went (the cache folder of the look's bake)
  // The first start's shader warm-up stamp and GL renderer (shader_warmup.h; "" when it does
  // not help): after a bake whose maps this GL has not drawn yet (their float formats are
  // variants of their own: 1.1 s on llvmpipe's UI thread), the worker runs `eyetooth warm` for
  // the look with them, and bakeCompilingShaders() holds the viewport's frames meanwhile. Once
  // per stamp and set of baked shaders (bakeWarmupStamp). warmKnown: the viewport's first frame
  // has set the two (a requested start waits for it).
  std::string warmStamp, glRenderer;
  bool warmKnown = false;
};

// Whether the bake's warm-up holds the viewport's frames now: the worker's own flag, set before
// its maps are written (the viewport asks it just before it would draw).
bool bakeCompilingShaders();

// Starts a requested bake of `look`, mirrors the worker's progress into `job`, finishes it.
// Call once per frame; true on the frame a bake finished (its result in job.status).
bool stepBakeJob(BakeJob& job, const Look& look);
// Cancels and joins a running bake (the editor closing).
void stopBakeJob();

}  // namespace eyetooth::editor
