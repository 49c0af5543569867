#include "app/export/turntable_merge.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "render/core/atomic_file.h"
#include "render/core/exr_writer.h"
#include "render/core/image.h"
#include "render/core/json_path.h"

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace eyetooth {

namespace {

struct Fragment {
  std::string path;
  FrameRange range;
  json j;
};

// "frame.manifest.0031-0060.json" -> stem "frame", 31, 60.
bool parseFragmentName(const std::string& name, std::string& stem, FrameRange& r) {
  static const std::regex kName(R"(^(.*)\.manifest\.([0-9]{1,9})-([0-9]{1,9})\.json$)");
  std::smatch m;
  if (!std::regex_match(name, m, kName)) return false;
  stem = m[1].str();
  r.first = std::stoi(m[2].str());
  r.last = std::stoi(m[3].str());
  return r.first >= 1 && r.first <= r.last;
}

// "1-3, 7, 9-12"
std::string listFrames(const std::vector<int>& frames) {
  std::string out;
  for (size_t i = 0; i < frames.size();) {
    size_t k = i;
    while (k + 1 < frames.size() && frames[k + 1] == frames[k] + 1) ++k;
    if (!out.empty()) out += ", ";
    out += std::to_string(frames[i]) + (k > i ? "-" + std::to_string(frames[k]) : "");
    if (out.size() > 200) return out + ", ...";
    i = k + 1;
  }
  return out;
}

std::string named(const std::string& path) { return "'" + utf8Lossy(path) + "'"; }

// The first setting (besides those a task may choose freely) where two fragments differ.
std::string differingSetting(const json& a, const json& b) {
  static const std::set<std::string> kPerTask = {"range", "async", "writer_threads", "manifest"};
  const json& sa = a.value("settings", json::object());
  const json& sb = b.value("settings", json::object());
  for (auto it = sa.begin(); it != sa.end(); ++it)
    if (!kPerTask.count(it.key()) && (!sb.contains(it.key()) || sb[it.key()] != it.value())) return it.key();
  for (auto it = sb.begin(); it != sb.end(); ++it)
    if (!kPerTask.count(it.key()) && !sa.contains(it.key())) return it.key();
  if (a.value("look_fnv1a64", "") != b.value("look_fnv1a64", "")) return "look";
  return "";
}

}  // namespace

namespace {
std::string merge(const std::string& where, const std::string& manifestOut, MergeResult& out);
}

std::string mergeTurntableFragments(const std::string& where, const std::string& manifestOut, MergeResult& out) {
  out = MergeResult();
  try {
    return merge(where, manifestOut, out);
  } catch (const nlohmann::json::exception& e) {  // a fragment edited by hand into another shape
    return "--merge " + named(where) + ": a fragment is malformed: " + std::string(e.what()).substr(0, 200);
  }
}

namespace {

std::string merge(const std::string& where, const std::string& manifestOut, MergeResult& out) {
  std::error_code ec;
  fs::path dir;
  std::string stem;  // "" = any, but only one
  if (fs::is_directory(where, ec)) {
    dir = where;
  } else {
    const std::string suffix = ".manifest.json";
    const std::string name = fs::path(where).filename().string();
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      return "--merge " + named(where) + ": expected a folder of manifest fragments or the whole manifest's name "
             "(e.g. out/frame.manifest.json)";
    dir = fs::path(where).parent_path();
    stem = name.substr(0, name.size() - suffix.size());
    if (dir.empty()) dir = ".";
    if (!fs::is_directory(dir, ec)) return "--merge " + named(where) + ": folder " + named(dir.string()) + " does not exist";
  }

  std::map<std::string, std::vector<Fragment>> byStem;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::string s;
    Fragment f;
    if (!parseFragmentName(it->path().filename().string(), s, f.range)) continue;
    if (!stem.empty() && s != stem) continue;
    f.path = it->path().string();
    byStem[s].push_back(std::move(f));
  }
  if (ec) return "--merge: cannot list " + named(dir.string()) + ": " + ec.message();
  if (byStem.empty())
    return "--merge: no manifest fragments (NAME.manifest.FIRST-LAST.json, written by turntable --range or --task) in " +
           named(dir.string()) + (stem.empty() ? "" : " for " + named(stem));
  if (byStem.size() > 1) {
    std::string names;
    for (auto& [s, v] : byStem) names += (names.empty() ? "" : ", ") + named(s);
    return "--merge: " + named(dir.string()) + " holds fragments of several sequences (" + names +
           "): name one, e.g. --merge " + (dir / (byStem.begin()->first + ".manifest.json")).string();
  }
  stem = byStem.begin()->first;
  std::vector<Fragment>& frags = byStem.begin()->second;
  std::sort(frags.begin(), frags.end(), [](const Fragment& a, const Fragment& b) {
    return a.range.first != b.range.first ? a.range.first < b.range.first : a.range.last < b.range.last;
  });

  for (Fragment& f : frags) {
    try {
      f.j = json::parse(readFile(f.path, size_t(64) << 20));
    } catch (const std::exception& e) {
      return named(f.path) + ": not a readable manifest: " + std::string(e.what()).substr(0, 200);
    }
    if (!f.j.is_object() || f.j.value("format", "") != "eyetooth-turntable")
      return named(f.path) + ": not an eyetooth turntable manifest";
    const std::string status = f.j.value("status", "");
    if (status != "complete")
      return named(f.path) + ": the task is '" + status + "', not complete: run it again with --resume, then merge";
    if (f.j.value("kind", "") != "fragment") return named(f.path) + ": not a fragment (kind '" + f.j.value("kind", "") + "')";
  }

  const Fragment& ref = frags.front();
  const json& rs = ref.j["settings"];
  for (const Fragment& f : frags) {
    if (f.j.value("pixel_settings_hash", "") != ref.j.value("pixel_settings_hash", "") ||
        !differingSetting(f.j, ref.j).empty()) {
      const std::string what = differingSetting(f.j, ref.j);
      return named(f.path) + " was rendered with other settings than " + named(ref.path) + " (" +
             (what.empty() ? std::string("pixel_settings_hash") : "settings." + what) +
             " differs): render every task with the same command and options";
    }
  }

  int w = 0, h = 0;
  try {
    w = rs.at("size").at(0).get<int>();
    h = rs.at("size").at(1).get<int>();
  } catch (const std::exception&) {
    return named(ref.path) + ": settings.size is not [width, height]";
  }
  out.frames = rs.value("frames", 0);
  if (out.frames < 1) return named(ref.path) + ": settings.frames is missing";
  for (const json& o : rs.value("outputs", json::array())) {
    std::string p;
    if (!pathFromJson(o, p)) return named(ref.path) + ": settings.outputs holds a value that is not a path";
    out.outputs.push_back(p);
  }
  out.fps = rs.value("fps", 24.0);
  const bool transparent = rs.value("transparent", false);
  const std::vector<std::string> exrChannels = rs.value("exr_channels", std::vector<std::string>{});

  // Every frame once (a frame two tasks rendered must name the same files), then coverage.
  std::map<int, json> frames;
  std::map<int, std::string> from;
  for (const Fragment& f : frags)
    for (const json& r : f.j.value("frames", json::array())) {
      const int n = r.value("frame", 0);
      if (n < f.range.first || n > f.range.last)
        return named(f.path) + ": frame " + std::to_string(n) + " lies outside its range";
      auto [it, inserted] = frames.emplace(n, r);
      if (!inserted && it->second["files"] != r["files"])
        return "frame " + std::to_string(n) + " is in " + named(from[n]) + " and " + named(f.path) +
               " with different files";
      if (inserted) from[n] = f.path;
    }
  for (const Fragment& f : frags)
    for (int n = f.range.first; n <= f.range.last; ++n)
      if (!frames.count(n))
        return named(f.path) + ": frame " + std::to_string(n) + " of its range is not listed: run the task again";
  std::vector<int> missing;
  for (int n = 1; n <= out.frames; ++n)
    if (!frames.count(n)) missing.push_back(n);
  if (!missing.empty())
    return "frames " + listFrames(missing) + " of " + std::to_string(out.frames) + " are missing: no fragment in " +
           named(dir.string()) + " holds them (a task not run yet?)";
  out.range = {frames.begin()->first, frames.rbegin()->first};

  // The files themselves: present, the right size and channels, every scanline there.
  for (auto& [n, r] : frames)
    for (const json& fj : r.value("files", json::array())) {
      std::string path;
      if (!pathFromJson(fj, path)) return "frame " + std::to_string(n) + ": a file entry is not a path";
      const ImageFileKind kind = imageFileKindFor(path);
      std::vector<std::string> want =
          kind == ImageFileKind::Exr ? exrChannels : std::vector<std::string>{"R", "G", "B"};
      if (kind == ImageFileKind::Png && transparent) want.push_back("A");
      if (auto e = validateImageFile(path, w, h, want); !e.empty())
        return "frame " + std::to_string(n) + ": " + named(path) + ": " + e;
    }

  // The whole manifest: the reference fragment's description of the sequence, every frame,
  // and where each part came from.
  json whole = ref.j;
  whole["kind"] = "sequence";
  whole["status"] = "complete";
  whole.erase("error");
  whole["settings"]["range"] = {out.range.first, out.range.last};
  whole["settings"].erase("manifest");
  json list = json::array();
  for (auto& [n, r] : frames) list.push_back(r);
  whole["frames"] = list;
  double elapsed = 0.0;
  json parts = json::array();
  std::set<std::string> renderers;
  for (const Fragment& f : frags) {
    elapsed += f.j.value("elapsed_s", 0.0);
    const json gl = f.j.value("gl", json::object());
    renderers.insert(gl.value("renderer", ""));
    parts.push_back({{"manifest", jsonFromPath<json>(fs::path(f.path).filename().string())},
                     {"range", {f.range.first, f.range.last}},
                     {"gl", gl},
                     {"elapsed_s", f.j.value("elapsed_s", 0.0)},
                     {"command_line", f.j.value("command_line", json::array())}});
    out.fragments.push_back(f.path);
  }
  whole["elapsed_s"] = elapsed;  // render time summed over the tasks
  whole["merged_from"] = parts;
  if (renderers.size() > 1) {
    std::string names;
    for (auto& r : renderers) names += (names.empty() ? "" : "; ") + r;
    out.warnings.push_back("the tasks ran on different GL renderers (" + names +
                           "): software renderers such as llvmpipe are not bit-identical across CPUs, so frames "
                           "may differ slightly where the tasks meet");
    whole["gl"]["mixed"] = true;
  }

  out.manifestPath = manifestOut.empty() ? (dir / (stem + ".manifest.json")).string() : manifestOut;
  if (std::find(out.fragments.begin(), out.fragments.end(), out.manifestPath) != out.fragments.end())
    return "--manifest " + named(out.manifestPath) + " would overwrite a fragment";
  try {
    writeFileAtomically(out.manifestPath, whole.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

}  // namespace eyetooth
