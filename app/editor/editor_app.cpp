#include "app/editor/editor_app.h"

#include "app/editor/export_dialog.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "app/editor/editor_actions.h"
#include "app/editor/editor_settings.h"
#include "app/editor/editor_ui.h"
#include "app/editor/glfw_context.h"
#include "app/editor/scene_actions.h"
#include "app/editor/viewport.h"
#include "render/gl/gl.h"
#include "render/core/atomic_file.h"
#include "render/core/image.h"
#include "render/core/preset.h"
#include "render/gl/shader_program.h"

namespace fs = std::filesystem;

namespace eyetooth::editor {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kReloadInterval = 0.25;  // s between shader file checks
constexpr double kIdleWait = 0.25;        // s to sleep waiting for events when nothing moves
constexpr double kBusyAfterEvent = 0.5;   // s of full-rate frames after input (ImGui settles)
constexpr double kJobPoll = 0.05;         // s between frames while a script waits for a background job

std::vector<std::string> gDropped;  // filled by the GLFW drop callback, read each frame
// Set by the reference's worker with the empty event that wakes the loop for its new image: such
// a wake-up is not input, so it does not start the full-rate frames that follow input.
std::atomic<bool> gReferenceWoke{false};

void onDrop(GLFWwindow*, int count, const char** paths) {
  for (int i = 0; i < count; ++i) gDropped.emplace_back(paths[i]);
}

void applyStyle() {
  ImGui::StyleColorsDark();
  ImGuiStyle& st = ImGui::GetStyle();
  st.WindowRounding = 0.0f;
  st.FrameRounding = 3.0f;
  st.GrabRounding = 3.0f;
  st.TabRounding = 3.0f;
  st.PopupRounding = 4.0f;
  st.FramePadding = ImVec2(6, 4);
  st.ItemSpacing = ImVec2(8, 5);
  st.WindowBorderSize = 0.0f;
  st.ScrollbarSize = 12.0f;
  ImVec4* c = st.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(0.13f, 0.135f, 0.145f, 1.0f);
  c[ImGuiCol_ChildBg] = ImVec4(0.13f, 0.135f, 0.145f, 1.0f);
  c[ImGuiCol_MenuBarBg] = ImVec4(0.10f, 0.105f, 0.115f, 1.0f);
  c[ImGuiCol_Header] = ImVec4(0.22f, 0.23f, 0.25f, 1.0f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.28f, 0.30f, 0.33f, 1.0f);
  c[ImGuiCol_HeaderActive] = ImVec4(0.32f, 0.34f, 0.38f, 1.0f);
  c[ImGuiCol_FrameBg] = ImVec4(0.19f, 0.20f, 0.22f, 1.0f);
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.25f, 0.26f, 0.29f, 1.0f);
  c[ImGuiCol_FrameBgActive] = ImVec4(0.29f, 0.30f, 0.34f, 1.0f);
  c[ImGuiCol_SliderGrab] = ImVec4(0.85f, 0.62f, 0.30f, 1.0f);
  c[ImGuiCol_SliderGrabActive] = ImVec4(0.95f, 0.72f, 0.38f, 1.0f);
  c[ImGuiCol_CheckMark] = ImVec4(0.95f, 0.72f, 0.38f, 1.0f);
  c[ImGuiCol_Button] = ImVec4(0.22f, 0.23f, 0.25f, 1.0f);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.30f, 0.31f, 0.34f, 1.0f);
  c[ImGuiCol_ButtonActive] = ImVec4(0.36f, 0.37f, 0.41f, 1.0f);
  c[ImGuiCol_Tab] = ImVec4(0.16f, 0.17f, 0.18f, 1.0f);
  c[ImGuiCol_TabHovered] = ImVec4(0.30f, 0.31f, 0.34f, 1.0f);
  c[ImGuiCol_TabActive] = ImVec4(0.25f, 0.26f, 0.29f, 1.0f);
}

void loadFont() {
  const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";  // fonts-dejavu-core; else built-in
  std::error_code ec;
  if (fs::exists(kFont, ec)) ImGui::GetIO().Fonts->AddFontFromFileTTF(kFont, 15.0f);
}

std::string sourceTree() {
#ifdef EYETOOTH_SOURCE_DIR
  std::error_code ec;
  if (fs::is_directory(fs::path(EYETOOTH_SOURCE_DIR) / "presets", ec)) return EYETOOTH_SOURCE_DIR;
#endif
  return "";
}

// The back buffer, before the swap (its contents are undefined after).
void writeWindowShot(EditorState& s, int w, int h) {
  std::vector<unsigned char> bytes(size_t(w) * h * 4);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
  Image img(w, h, 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w * 4; ++x)
      img.pixels[size_t(y) * w * 4 + x] = x % 4 == 3 ? 1.0f : bytes[size_t(h - 1 - y) * w * 4 + x] / 255.0f;
  try {
    writeImage(s.windowShotPath, img);
    showMessage(s, "window screenshot " + s.windowShotPath);
  } catch (const std::exception& e) {
    showMessage(s, std::string("window screenshot failed: ") + e.what(), true);
  }
  s.windowShotPath.clear();
}

}  // namespace

int runEditor(const EditorOptions& opt) {
  EditorState s;
  s.noConfig = opt.noConfig;
  s.sourceDir = sourceTree();
  if (!opt.presetPath.empty() && isMeshFile(opt.presetPath)) {
    startWithMesh(s, opt.presetPath);  // a mesh that cannot be loaded leaves the defaults, with its error shown
  } else if (!opt.presetPath.empty()) {
    try {
      s.doc.open(opt.presetPath);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "eyetooth: %s\n", e.what());
      return 2;
    }
    s.settings.lastDir = fs::absolute(opt.presetPath).parent_path().string();
  }
  if (!opt.overrides.empty()) {
    Look l = s.doc.look();
    for (const auto& o : opt.overrides)
      if (auto e = applyOverride(o, l); !e.empty()) {
        std::fprintf(stderr, "eyetooth: edit: %s\n", e.c_str());
        return 2;
      }
    s.doc.applyLook(l);
  }

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  static std::string iniPath;  // io.IniFilename keeps the pointer
  io.IniFilename = nullptr;
  registerSettingsHandler(s.settings);
  const std::string configDir = opt.noConfig ? "" : configDirectory();
  if (!configDir.empty()) {
    std::error_code ec;
    fs::create_directories(configDir, ec);
    iniPath = configDir + "/editor.ini";
    ImGui::LoadIniSettingsFromDisk(iniPath.c_str());
    if (!ec) io.IniFilename = iniPath.c_str();
  }
  WindowGeometry geometry = s.settings.window;
  if (opt.width > 0 && opt.height > 0) {
    geometry.width = opt.width;
    geometry.height = opt.height;
    geometry.maximized = false;
  }

  int exitCode = 0;
  const bool mesaCacheHadEntries = mesaShaderCacheHasEntries();  // before the context makes its folder
  try {
    GlfwContext ctx(windowTitle(s), geometry);
    GLFWwindow* window = ctx.window();
    glfwSetDropCallback(window, onDrop);
    applyStyle();
    loadFont();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 450 core");
    {
      ShaderLibrary shaders(ShaderSources::fromEnvironment());
      ViewportRenderers renderers(shaders, [] {
        gReferenceWoke = true;
        glfwPostEmptyEvent();  // thread-safe in GLFW
      });
      renderers.shaderWarmup = opt.shaderWarmup;
      renderers.mesaCacheHadEntries = mesaCacheHadEntries;
      renderers.verbose = opt.verbose;
      loadProgramRecord(renderers);
      FrameInfo info;
      info.glRenderer = queryGlInfo().renderer;
      if (opt.verbose) std::fprintf(stderr, "eyetooth: edit: GL %s\n", info.glRenderer.c_str());
      s.message = "ready: " + (s.doc.path().empty() ? std::string("default look") : s.doc.path());
      if (!s.scene.opening.empty()) s.message = "opening " + s.scene.opening;

      size_t scriptPos = 0;
      int waitFrames = 0;
      std::string title;
      auto lastReload = Clock::now(), lastEvent = Clock::now();
      double uiOtherMs = 0.0;  // an interaction frame's UI frame besides its render, smoothed (ms)
      while (!s.quit) {
        const bool scripting = scriptPos < opt.script.size() || s.input.busy();
        // A new environment prefilters in steps, one per frame (viewport.cpp): keep the frames coming.
        const bool busy = scripting || ImGui::IsAnyItemActive() || s.bakeJob.running || renderers.environmentPending() || renderers.refining() || renderers.antialiasing() ||
                          !s.scene.loadingMesh.empty() || renderers.warming ||
                          std::chrono::duration<double>(Clock::now() - lastEvent).count() < kBusyAfterEvent;
        // A script waiting for the reference leaves the CPU to it, as an idle window does; so do
        // textures being read or generated on workers (polled every kJobPoll, not at full rate).
        // While a first start's shader warm-up runs (shader_warmup.h), or a bake's (bake_job.h), the
        // viewport draws nothing and the two cores are the warm-up's: UI frames as events come, else
        // every kJobPoll.
        const bool jobWait = s.scriptWaitsForJob || renderers.shadersCompiling() ||
                             (!busy && (renderers.sceneLoading || renderers.a.texturesPending()));
        s.scriptWaitsForJob = false;
        if (busy && !jobWait) {
          glfwPollEvents();
        } else {
          const auto t0 = Clock::now();
          const double timeout = jobWait ? kJobPoll : kIdleWait;
          glfwWaitEventsTimeout(timeout);
          const bool woke = gReferenceWoke.exchange(false);
          if (std::chrono::duration<double>(Clock::now() - t0).count() < timeout * 0.9 && !woke)
            lastEvent = Clock::now();
        }
        const auto frameStart = Clock::now();  // frame time excludes waiting for events
        if (!gDropped.empty()) {
          dropFiles(s, gDropped);
          gDropped.clear();
          lastEvent = Clock::now();
        }
        if (glfwWindowShouldClose(window)) {
          glfwSetWindowShouldClose(window, GLFW_FALSE);
          requestQuit(s);
        }
        if (std::chrono::duration<double>(Clock::now() - lastReload).count() >= kReloadInterval) {
          lastReload = Clock::now();
          if (shaders.reloadChanged()) renderers.invalidate();
          s.shaderError = shaders.lastError();
        }

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        if (waitFrames == 0) s.input.apply(s);
        ImGui::NewFrame();

        if (waitFrames > 0) {
          --waitFrames;
        } else if (scriptPos < opt.script.size() && !s.input.busy() && s.scene.loadingMesh.empty() &&
                   ImGui::GetTime() >= s.scriptResumeTime) {
          // A script waits for a mesh being imported (as a person would), then goes on.
          const ScriptAction& a = opt.script[scriptPos++];
          std::string err;
          switch (runScriptAction(s, a, waitFrames, err)) {
            case ScriptStep::Next: break;
            case ScriptStep::Quit: s.quit = true; break;
            case ScriptStep::Again: --scriptPos; break;
            case ScriptStep::Failed:
              std::fprintf(stderr, "eyetooth: edit: %s:%d: %s: %s\n", opt.scriptName.c_str(), a.line,
                           a.verb.c_str(), err.c_str());
              exitCode = 1;
              s.quit = true;
              break;
          }
        }
        handleShortcuts(s);
        updateExport(s, shaders);
        if (stepBakeJob(s.bakeJob, s.doc.look())) {
          s.message = s.bakeJob.status;
          s.messageIsError = s.bakeJob.statusIsError;
        }
        drawEditorUi(s, renderers, info);
        // A gesture whose widget vanished (collapsed, popup closed) ends here.
        if (s.doc.inGesture() && !ImGui::IsAnyItemActive() && ImGui::GetTime() > s.wheelGestureEnd)
          s.doc.endGesture();

        if (const std::string t = windowTitle(s); t != title) {
          glfwSetWindowTitle(window, t.c_str());
          title = t;
        }
        ImGui::Render();
        int fbw, fbh;
        glfwGetFramebufferSize(window, &fbw, &fbh);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, fbw, fbh);
        // The main windows' background (they draw none: editor_ui.cpp kClearedBackground).
        const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
        glClearColor(bg.x, bg.y, bg.z, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (!s.windowShotPath.empty()) writeWindowShot(s, fbw, fbh);
        if (renderers.interactionRendered) {
          // The interaction frames aim at 30 fps of the window: the rest of this UI frame's work
          // (its drawing above, finished here) counts too, smoothed over frames (a script action
          // or a bake step now and then); timed before the swap, whose vsync wait is not work.
          glFinish();
          const double work = std::chrono::duration<double, std::milli>(Clock::now() - frameStart).count();
          const double other = std::max(0.0, work - renderers.renderMs);
          uiOtherMs = uiOtherMs > 0.0 ? 0.7 * uiOtherMs + 0.3 * other : other;
          renderers.interaction.record(renderers.renderMs, uiOtherMs);
        }
        glfwSwapBuffers(window);

        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - frameStart).count();
        info.frameMs = info.frameMs == 0.0 ? ms : info.frameMs * 0.9 + ms * 0.1;
        s.frameLog.record(ms, renderers.interactionRendered);
        renderers.interactionRendered = false;
      }
      stopBakeJob();  // a bake in flight is cancelled: nothing half-written lands
      saveProgramRecord(renderers);
      s.settings.window = ctx.geometry();
      if (io.IniFilename) ImGui::SaveIniSettingsToDisk(io.IniFilename);
    }
    shutdownExport();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "eyetooth: edit: %s\n", e.what());
    exitCode = 1;
  }
  ImGui::DestroyContext();
  if (!opt.frameLogPath.empty()) {
    try {
      writeFileAtomically(opt.frameLogPath, s.frameLog.toJson());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "eyetooth: edit: --frame-log: %s\n", e.what());
      if (exitCode == 0) exitCode = 1;
    }
  }
  return exitCode;
}

}  // namespace eyetooth::editor
