#include "app/editor/reference_view.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "app/editor/editor_actions.h"

namespace eyetooth::editor {

namespace {

constexpr int kSppChoices[] = {16, 64, 256, 1024, 4096};
constexpr float kScaleChoices[] = {0.25f, 0.5f, 1.0f};

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A display image (row 0 at the top) into `tex` (GL rows, bottom first), reallocated on a new size.
void upload(Texture2D& tex, const Image& img) {
  if (tex.width() != img.width || tex.height() != img.height) tex = Texture2D(GL_RGBA8, img.width, img.height);
  std::vector<float> flipped(img.pixels.size());
  const size_t row = size_t(img.width) * 4;
  for (int y = 0; y < img.height; ++y)
    std::copy_n(&img.pixels[size_t(img.height - 1 - y) * row], row, &flipped[size_t(y) * row]);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(tex.id(), 0, 0, 0, img.width, img.height, GL_RGBA, GL_FLOAT, flipped.data());
}

}  // namespace

bool referenceIsB(const CompareState& c) { return c.hasB && c.bSource == BSource::Reference; }

void setReferenceB(EditorState& s, bool on) {
  CompareState& c = s.compare;
  if (on == referenceIsB(c)) return;
  if (on) {
    c.reference.savedHasB = c.hasB;
    c.reference.savedLabel = c.bLabel;
    c.hasB = true;
    c.bSource = BSource::Reference;
    c.bLabel = "reference";
    if (c.mode == ViewMode::A) c.mode = ViewMode::Split;
    showMessage(s, "B = the path-traced reference of the current look");
  } else {
    c.bSource = BSource::Look;
    c.hasB = c.reference.savedHasB;
    c.bLabel = c.reference.savedLabel;
    if (!c.hasB) c.mode = ViewMode::A;
    showMessage(s, "reference off");
  }
}

void referenceSize(int w, int h, float scale, int& rw, int& rh) {
  double k = std::clamp(double(scale), 0.05, 1.0);
  const double longer = std::max(w, h) * k;
  if (longer > kReferenceMaxSide) k *= kReferenceMaxSide / longer;
  rw = std::max(1, int(std::lround(w * k)));
  rh = std::max(1, int(std::lround(h * k)));
}

std::string referenceStatusText(const ReferenceView& v) {
  if (!v.error.empty()) return v.error;
  if (v.paused) return "paused (the view shows A only)";
  if (v.restarting) return v.shownSamples == 0 ? "tracing the first samples..." : "restarting...";
  char buf[160];
  const int n = std::snprintf(buf, sizeof buf, "%d/%d spp", v.samples, v.targetSpp);
  std::string text(buf, size_t(std::max(0, n)));
  if (!v.done && v.passFraction >= 0.01) text += " (next pass " + std::to_string(int(v.passFraction * 100.0)) + "%)";
  std::snprintf(buf, sizeof buf, "  %.2f Mrays/s  %dx%d", v.raysPerSecond * 1e-6, v.width, v.height);
  return text + buf;
}

void stepReference(EditorState& s, ReferenceDisplay& d, int w, int h) {
  CompareState& c = s.compare;
  ReferenceView& v = c.reference;
  if (!referenceIsB(c)) {
    d.job.update(nullptr, 0, false, nowSeconds());
    if (!d.linear.pixels.empty() || d.texture.id()) {
      d.linear = Image();
      d.texture = Texture2D();
    }
    v.restarting = v.done = v.paused = false;
    v.samples = v.shownSamples = 0;
    v.error.clear();
    return;
  }
  const Look look = gatedLook(s.doc.look(), s.gate);  // as the viewport shows it
  ReferenceRequest req{look, 0, 0, v.brdf == 1 ? PathSettings::Brdf::Spec : PathSettings::Brdf::Physical};
  referenceSize(w, h, v.scale, req.width, req.height);
  v.paused = c.mode == ViewMode::A;
  d.job.update(&req, v.targetSpp, v.paused, nowSeconds());
  Image img;
  int samples = 0;
  if (d.job.takeImage(img, samples)) {
    d.linear = std::move(img);
    v.shownSamples = samples;
    d.shownTonemap = -1;
  }
  // Exposure and tone map are applied here, so changing them never restarts the trace.
  if (!d.linear.pixels.empty() &&
      (d.shownTonemap != look.i(P::post_tonemap) || d.shownExposure != look.f(P::post_exposure))) {
    upload(d.texture, displayReference(d.linear, look));
    d.shownTonemap = look.i(P::post_tonemap);
    d.shownExposure = look.f(P::post_exposure);
  }
  const ReferenceProgress p = d.job.progress();
  v.restarting = p.restarting;
  v.done = p.done;
  v.samples = p.samples;
  v.width = p.width;
  v.height = p.height;
  v.runs = p.runs;
  v.raysPerSecond = p.raysPerSecond;
  v.passFraction = p.passFraction;
  v.error = p.error;
}

const Texture2D& referenceTexture(ReferenceDisplay& d) {
  if (d.texture.id()) return d.texture;
  if (!d.black.id()) {
    d.black = Texture2D(GL_RGBA8, 1, 1);
    const float zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    glClearTexImage(d.black.id(), 0, GL_RGBA, GL_FLOAT, zero);
  }
  return d.black;
}

void drawReferenceToolbar(EditorState& s) {
  ReferenceView& v = s.compare.reference;
  ImGui::AlignTextToFramePadding();
  ImGui::TextDisabled("reference");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90.0f);
  const char* brdfs[] = {"physical", "spec"};
  ImGui::Combo("##reference-brdf", &v.brdf, brdfs, 2);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "physical: what the real-time approximations stand for, simulated (subsurface scattering,\n"
        "refraction through the cornea, area lights)\n"
        "spec: exactly the real-time BRDFs with full visibility (where they agree, the raster is right)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90.0f);
  char preview[32];
  std::snprintf(preview, sizeof preview, "%d spp", v.targetSpp);
  if (ImGui::BeginCombo("##reference-spp", preview)) {
    for (int n : kSppChoices) {
      std::snprintf(preview, sizeof preview, "%d spp", n);
      if (ImGui::Selectable(preview, n == v.targetSpp)) v.targetSpp = n;
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("samples per pixel to stop at (noise falls as 1/sqrt(samples))");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90.0f);
  const char* scales[] = {"1/4 size", "1/2 size", "full size"};
  int scale = 1;
  for (int i = 0; i < 3; ++i)
    if (std::abs(v.scale - kScaleChoices[i]) < 1e-3f) scale = i;
  if (ImGui::Combo("##reference-scale", &scale, scales, 3)) v.scale = kScaleChoices[scale];
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("traced at this fraction of the viewport's pixels (at most %d wide), shown stretched",
                      kReferenceMaxSide);
  ImGui::SameLine();
  const std::string status = referenceStatusText(v);
  if (!v.error.empty())
    ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", status.c_str());
  else
    ImGui::TextDisabled("%s", status.c_str());
}

}  // namespace eyetooth::editor
