#include "app/export/turntable_settings.h"
#include "app/export/frame_encoder.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "render/core/exr_writer.h"
#include "render/core/fnv.h"
#include "render/core/preset.h"
#include "render/gl/renderer.h"

namespace fs = std::filesystem;

namespace eyetooth {

const char* turnTargetName(TurnTarget t) {
  switch (t) {
    case TurnTarget::Model: return "model";
    case TurnTarget::Environment: return "environment";
    case TurnTarget::Light: return "light";
    case TurnTarget::Camera: return "camera";
  }
  return "?";
}

bool parseTurnTarget(const std::string& s, TurnTarget& out) {
  for (TurnTarget t : {TurnTarget::Model, TurnTarget::Environment, TurnTarget::Light, TurnTarget::Camera})
    if (s == turnTargetName(t)) {
      out = t;
      return true;
    }
  return false;
}

const char* pupilModeName(PupilMode m) { return m == PupilMode::Settle ? "settle" : "animate"; }

namespace {

bool hasExrOutput(const TurntableSettings& s) {
  for (const std::string& o : s.outputs) {
    FramePattern p;
    if (p.parse(o).empty() && imageFileKindFor(p.expand(s.range.first)) == ImageFileKind::Exr) return true;
  }
  return false;
}

}  // namespace

std::string validateSettings(const TurntableSettings& s) {
  std::vector<Aov> aovs;
  if (auto e = parseAovList(s.aovs, allAovs(), aovs); !e.empty()) return e;
  if (s.cryptomatte && std::find(aovs.begin(), aovs.end(), Aov::MaterialId) == aovs.end())
    return "--cryptomatte needs the material AOV (--aovs all, or a list with material)";
  if (!std::isfinite(s.angleDeg) || std::abs(s.angleDeg) > kMaxTurnAngleDeg)
    return "angle must be a finite number of degrees within ±36000";
  if (s.axis != 'x' && s.axis != 'y' && s.axis != 'z') return "axis must be x, y or z";
  if ((s.turn == TurnTarget::Model || s.turn == TurnTarget::Environment) && s.axis != 'y')
    return std::string("--turn ") + turnTargetName(s.turn) + " turns about y only (scene.rotation_y, env.rotation); "
           "use --turn camera or light for another axis";
  if (s.frames < 1 || s.frames > kMaxFrameNumber) return "frame count must be 1.." + std::to_string(kMaxFrameNumber);
  if (s.range.first < 1 || s.range.last < s.range.first || s.range.last > kMaxFrameNumber)
    return "frame range must satisfy 1 <= FIRST <= LAST <= " + std::to_string(kMaxFrameNumber);
  if (s.supersample < 1 || s.supersample > 4) return "supersample must be 1, 2, 3 or 4";
  if (s.width < 1 || s.height < 1 || s.width * s.supersample > kMaxImageDim || s.height * s.supersample > kMaxImageDim)
    return "size × supersample must stay within 1.." + std::to_string(kMaxImageDim) + " pixels a side";
  if (s.outputs.empty()) return "no output given (--out PATTERN)";
  if (!isExrCompression(s.compression))
    return "compression '" + s.compression + "' is not one of none, rle, zip, zips, piz, pxr24, b44, b44a, dwaa, dwab";
  if (s.cryptomatte && hasExrOutput(s))  // Cryptomatte's ids are hashes: any change breaks the mattes
    if (const auto c = alteredDataChannels(s.compression, {}, true); !c.empty())
      return "--cryptomatte needs a compression that keeps its ids exact: " +
             exrCompressionName(s.compression) + " changes " + c.front() +
             " (use zip, zips, piz, rle, none, b44 or b44a)";
  if (!(s.fps > 0.0 && s.fps <= kMaxFps)) return "fps must be in (0, 1000]";
  if (s.resume && s.overwrite) return "--resume and --overwrite exclude each other";
  if (s.writerThreads < 1 || s.writerThreads > kMaxWriterThreads) return "writer threads must be 1..16";
  return "";
}

std::string lossyDataWarning(const TurntableSettings& s) {
  std::vector<Aov> aovs;
  if (!hasExrOutput(s) || !parseAovList(s.aovs, allAovs(), aovs).empty()) return "";
  const std::vector<std::string> altered = alteredDataChannels(s.compression, aovs, false);
  if (altered.empty()) return "";
  std::string names;
  for (const std::string& c : altered) names += (names.empty() ? "" : ", ") + c;
  return "compression " + exrCompressionName(s.compression) + " changes the values of the data layers' " +
         names + " (lossy); zip, zips, piz, rle or none keep them exact";
}

double frameAngleDeg(const TurntableSettings& s, int frame) {
  // (angle · (f-1)) / N: exact 360 at f = N+1 for any N, so the wrap below gives exactly 0.
  const double raw = (s.angleDeg * double(frame - 1)) / double(s.frames);
  const double wrapped = std::fmod(raw, 360.0);
  return s.clockwise ? -wrapped : wrapped;
}

namespace {

// Keeps angles in the table's -360..360 range without changing what they mean.
float wrapDeg(double a) { return float(std::fmod(a, 360.0)); }

glm::dvec3 axisVector(char axis) {
  return axis == 'x' ? glm::dvec3(1, 0, 0) : axis == 'z' ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
}

glm::vec3 rotateAbout(glm::vec3 p, glm::vec3 centre, double deg, char axis) {
  const glm::dmat4 r = glm::rotate(glm::dmat4(1.0), glm::radians(deg), axisVector(axis));
  const glm::dvec3 d = glm::dvec3(p) - glm::dvec3(centre);
  return glm::vec3(glm::dvec3(centre) + glm::dvec3(r * glm::dvec4(d, 0.0)));
}

}  // namespace

std::string parseBlendshapeRamp(const std::string& text, BlendshapeRamp& out) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return "--blendshape '" + text + "': expected NAME=FROM:TO or NAME=WEIGHT";
  BlendshapeRamp r;
  r.name = text.substr(0, eq);
  const std::string v = text.substr(eq + 1);
  const auto colon = v.find(':');
  auto num = [](const std::string& t, float& x) {
    // Plain decimal only: from_chars takes no hex, no leading spaces or '+'; inf and nan fail isfinite.
    double d = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), d, std::chars_format::general);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size() || !std::isfinite(d) ||
        d < kMinBlendshapeWeight || d > kMaxBlendshapeWeight)
      return false;
    x = float(d);
    return true;
  };
  const bool ok = colon == std::string::npos ? num(v, r.from) && num(v, r.to)
                                             : num(v.substr(0, colon), r.from) && num(v.substr(colon + 1), r.to);
  if (!ok) return "--blendshape '" + text + "': weights must be numbers in [-1, 2]";
  out = r;
  return "";
}

Look frameLook(const Look& base, const TurntableSettings& s, int frame) {
  Look l = base;
  for (const BlendshapeRamp& r : s.blendshapes) {
    const double t = s.frames > 1 ? double(frame - 1) / double(s.frames - 1) : 0.0;
    l.blendshapes[r.name] = float(r.from + (r.to - r.from) * std::min(1.0, std::max(0.0, t)));
  }
  const double a = frameAngleDeg(s, frame);
  if (a == 0.0) return l;  // bit-identical to the base: frame N+1 of a 360° turn equals frame 1
  switch (s.turn) {
    case TurnTarget::Model: l.setF(P::scene_rotation_y, wrapDeg(base.f(P::scene_rotation_y) + a)); break;
    case TurnTarget::Environment: l.setF(P::env_rotation, wrapDeg(base.f(P::env_rotation) + a)); break;
    case TurnTarget::Light:
      l.setV3(P::light0_position, rotateAbout(base.v3(P::light0_position), glm::vec3(0.0f), a, s.axis));
      break;
    case TurnTarget::Camera:
      l.setV3(P::camera_position,
              rotateAbout(base.v3(P::camera_position), base.v3(P::camera_target), a, s.axis));
      break;
  }
  return l;
}

namespace {

// "out/frame_####.exr" -> "out/frame.manifest" (token and trailing "._-" dropped).
fs::path manifestStem(const FramePattern& first) {
  const fs::path whole(first.prefix());  // without a token: the whole file name
  const fs::path dir = whole.parent_path();
  std::string stem = first.hasToken() ? whole.filename().string() : whole.stem().string();
  while (!stem.empty() && (stem.back() == '.' || stem.back() == '_' || stem.back() == '-')) stem.pop_back();
  if (stem.empty()) stem = "turntable";
  return dir / (stem + ".manifest");
}

}  // namespace

std::string manifestPathFor(const FramePattern& first) { return manifestStem(first).string() + ".json"; }

bool isPartialRange(const TurntableSettings& s) { return s.range.first > 1 || s.range.last < s.frames; }

std::string fragmentManifestPathFor(const FramePattern& first, const FrameRange& r) {
  const int pad = std::max(4, first.padding());
  char buf[64];
  std::snprintf(buf, sizeof buf, ".%0*d-%0*d.json", pad, r.first, pad, r.last);
  return manifestStem(first).string() + buf;
}

std::string turntableManifestPath(const TurntableSettings& s, const FramePattern& first) {
  if (!s.manifestPath.empty()) return s.manifestPath;
  return isPartialRange(s) ? fragmentManifestPathFor(first, s.range) : manifestPathFor(first);
}

std::string taskFrameRange(int frames, int perTask, int task, FrameRange& out) {
  if (frames < 1) return "the sequence has no frames";
  if (perTask < 1 || perTask > kMaxFrameNumber)
    return "--frames-per-task " + std::to_string(perTask) + ": expected 1.." + std::to_string(kMaxFrameNumber);
  const int tasks = (frames + perTask - 1) / perTask;
  if (task < 1 || task > tasks)
    return "--task " + std::to_string(task) + ": " + std::to_string(frames) + " frames at " + std::to_string(perTask) +
           " per task make tasks 1.." + std::to_string(tasks);
  out.first = (task - 1) * perTask + 1;
  out.last = std::min(task * perTask, frames);
  return "";
}

std::string fnv1a64Hex(const std::string& bytes) { return hex16(fnv1a64(bytes)); }

std::string pixelSettingsHash(const Look& base, const TurntableSettings& s) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "turn=%s angle=%.17g axis=%c cw=%d frames=%d size=%dx%d ss=%d transparent=%d "
                "compression=%s pupil=%s fps=%.17g",
                turnTargetName(s.turn), s.angleDeg, s.axis, int(s.clockwise), s.frames, s.width, s.height,
                s.supersample, int(s.transparent), s.compression.c_str(), pupilModeName(s.pupil), s.fps);
  std::string ramps;
  for (const BlendshapeRamp& r : s.blendshapes)
    ramps += " blendshape=" + r.name + ":" + std::to_string(r.from) + ":" + std::to_string(r.to);
  return fnv1a64Hex(serializePreset(base) + buf + ramps);
}

}  // namespace eyetooth
