// eyetooth mesh convert|info|generate: mesh files through render/core/mesh_import.h.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/timing.h"
#include "render/core/mesh_import.h"

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace eyetooth {

namespace {

const char* kUsage =
    "usage: eyetooth mesh convert IN.obj|IN.obj.xz|IN.gltf|IN.glb --out OUT.glb [load options]\n"
    "       eyetooth mesh info FILE [--json] [load options]\n"
    "       eyetooth mesh generate OUT.obj [--triangles N]\n\n"
    "convert   load a head (OBJ + MTL, glTF) and write it as one binary glTF: millimetres\n"
    "          converted to metres, parts, material names and colours, blendshapes as\n"
    "          sparse morph targets\n"
    "info      load a mesh and print its parts, materials, triangle counts, blendshapes,\n"
    "          units (and whether they were guessed), warnings and the load time\n"
    "generate  write a UV-sphere OBJ with about N triangles (default 1000000) for load-time\n"
    "          benchmarks\n\n";

std::vector<cli::OptionSpec> loadSpecs() {
  return cli::group("Load", {
      {"blendshapes", "DIR", "OBJ only: a folder of same-topology OBJs / .obj.xz, one blendshape each"},
      {"units", "U", "Units of the file: auto (OBJ: guessed from its size; glTF: m), mm, cm, m, in"},
      {"subdivide", "N", "Catmull-Clark subdivision levels 0..3 (default 0)"},
  });
}

std::string parseLoadOptions(const cli::ParsedArgs& a, MeshImportOptions& o) {
  o.blendshapeDir = a.get("blendshapes");
  if (a.has("units") && !parseMeshUnits(a.get("units"), o.units))
    return "--units '" + a.get("units") + "': expected auto, mm, cm, m or in";
  if (a.has("subdivide")) {
    const std::string s = a.get("subdivide");
    if (s.size() != 1 || s[0] < '0' || s[0] > '3') return "--subdivide '" + s + "': expected 0, 1, 2 or 3";
    o.subdivisionLevels = s[0] - '0';
  }
  return "";
}

std::string unitsLine(const ImportedAsset& a) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s (%s; largest side %.4g %s = %.4g mm)", meshUnitsName(a.units),
                a.unitsGuessed ? "guessed from the size" : "not guessed", a.extentInFileUnits, meshUnitsName(a.units),
                a.extentInFileUnits * millimetresPer(a.units));
  return buf;
}

size_t triangleCount(const ImportedAsset& a) {
  size_t n = 0;
  for (const auto& p : a.parts) n += p.mesh.indices.size() / 3;
  return n;
}

void printWarnings(const ImportedAsset& a) {
  for (const auto& w : a.warnings) std::fprintf(stderr, "eyetooth: warning: %s\n", w.c_str());
}

// Loads, printing the one-line error on failure; returns false then.
bool load(const std::string& path, const MeshImportOptions& o, ImportedAsset& out, double& ms) {
  const auto t0 = SteadyClock::now();
  try {
    out = importMesh(path, o);
  } catch (const std::exception& e) {
    printError(e.what());
    return false;
  }
  ms = msSince(t0);
  return true;
}

std::string textureName(const TextureRef& t) { return t.image ? "(embedded)" : t.path; }

json infoJson(const ImportedAsset& a, double ms) {
  json j;
  j["file"] = a.path;
  j["units"] = meshUnitsName(a.units);
  j["units_guessed"] = a.unitsGuessed;
  j["extent_in_file_units"] = a.extentInFileUnits;
  j["extent_mm"] = a.extentInFileUnits * millimetresPer(a.units);
  j["load_ms"] = ms;
  j["triangles"] = triangleCount(a);
  j["parts"] = json::array();
  for (const auto& p : a.parts) {
    json jp;
    jp["name"] = p.name;
    jp["material"] = p.materialName;
    jp["triangles"] = p.mesh.indices.size() / 3;
    jp["vertices"] = p.mesh.positions.size();
    jp["source_faces"] = p.sourceFaces;
    jp["blendshapes"] = json::array();
    for (const auto& m : p.mesh.morphs)
      jp["blendshapes"].push_back({{"name", a.morphNames[size_t(m.target)]}, {"vertices", m.indices.size()}});
    j["parts"].push_back(jp);
  }
  j["materials"] = json::array();
  for (const auto& m : a.materials)
    j["materials"].push_back({{"name", m.name},
                              {"base_color", {m.baseColor.r, m.baseColor.g, m.baseColor.b}},
                              {"base_color_texture", textureName(m.baseColorTexture)},
                              {"normal_texture", textureName(m.normalTexture)},
                              {"specular_texture", textureName(m.specularTexture)}});
  j["blendshapes"] = a.morphNames;
  j["warnings"] = a.warnings;
  return j;
}

void printInfo(const ImportedAsset& a, double ms) {
  std::printf("file         %s\n", a.path.c_str());
  std::printf("units        %s\n", unitsLine(a).c_str());
  std::printf("load time    %.1f ms\n", ms);
  std::printf("parts        %zu, %zu triangles\n", a.parts.size(), triangleCount(a));
  size_t w = 4;
  for (const auto& p : a.parts) w = std::max(w, p.name.size());
  std::printf("  %-*s  %-20s %10s %10s  %s\n", int(w), "name", "material", "triangles", "vertices", "blendshapes");
  for (const auto& p : a.parts)
    std::printf("  %-*s  %-20s %10zu %10zu  %zu\n", int(w), p.name.c_str(), p.materialName.c_str(),
                p.mesh.indices.size() / 3, p.mesh.positions.size(), p.mesh.morphs.size());
  std::printf("materials    %zu\n", a.materials.size());
  for (const auto& m : a.materials) {
    std::printf("  %-24s base colour %.3g %.3g %.3g", m.name.c_str(), m.baseColor.r, m.baseColor.g, m.baseColor.b);
    if (m.baseColorTexture.present()) std::printf("  base colour map %s", textureName(m.baseColorTexture).c_str());
    if (m.normalTexture.present()) std::printf("  normal map %s", textureName(m.normalTexture).c_str());
    if (m.specularTexture.present()) std::printf("  specular map %s", textureName(m.specularTexture).c_str());
    std::printf("\n");
  }
  std::printf("blendshapes  %zu\n", a.morphNames.size());
  for (const auto& n : a.morphNames) std::printf("  %s\n", n.c_str());
  std::printf("warnings     %zu\n", a.warnings.size());
  for (const auto& n : a.warnings) std::printf("  %s\n", n.c_str());
}

}  // namespace

int cmdMesh(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0] == "--help" || argv[0] == "-h" || argv[0] == "help") {
    std::fprintf(argv.empty() ? stderr : stdout, "%s%s", kUsage, cli::formatOptions(loadSpecs()).c_str());
    return argv.empty() ? kExitUsage : kExitOk;
  }
  const std::string verb = argv[0];
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  auto usage = [&](const std::string& e) {
    printError("mesh " + verb + ": " + e);
    return kExitUsage;
  };
  std::vector<cli::OptionSpec> specs = loadSpecs();
  if (verb == "convert")
    specs.push_back({"out", "OUT.glb", "The binary glTF to write (atomically)", false, "Output"});
  else if (verb == "info")
    specs.push_back({"json", "", "Print JSON instead of text", false, "Output"});
  else if (verb == "generate")
    specs = {{"triangles", "N", "Triangles, 8..10000000 (default 1000000)"}};
  else
    return usage("unknown action (convert, info, generate)");
  cli::ParsedArgs args;
  if (auto e = cli::parseArgs(specs, rest, args, 1); !e.empty()) return usage(e);
  if (args.has("help")) {
    std::printf("%s%s", kUsage, cli::formatOptions(specs).c_str());
    return kExitOk;
  }
  if (args.positionals.size() != 1) return usage("expected one file");
  const std::string file = args.positionals[0];

  if (verb == "generate") {
    long long t = 1000000;
    if (args.has("triangles"))
      if (auto e = cli::parseInteger("triangles", args.get("triangles"), 8LL, (long long)kMaxMeshTriangles, t);
          !e.empty())
        return usage(e);
    try {
      writeBenchmarkObj(file, size_t(t));
    } catch (const std::exception& e) {
      printError(e.what());
      return kExitFailure;
    }
    std::printf("wrote %s\n", file.c_str());
    return kExitOk;
  }

  MeshImportOptions options;
  if (auto e = parseLoadOptions(args, options); !e.empty()) return usage(e);
  std::string out;
  if (verb == "convert") {
    if (!args.has("out")) return usage("--out OUT.glb is required");
    out = args.get("out");
    if (!(out.size() > 4 && out.compare(out.size() - 4, 4, ".glb") == 0))
      return usage("--out '" + out + "': expected a .glb file");
    fs::path dir = fs::path(out).parent_path();
    std::error_code ec;
    if (!dir.empty() && !fs::is_directory(dir, ec))
      return usage("--out '" + out + "': folder '" + dir.string() + "' does not exist");
  }
  ImportedAsset asset;
  double ms = 0.0;
  if (!load(file, options, asset, ms)) return kExitUsage;
  printWarnings(asset);
  if (verb == "info") {
    if (args.has("json"))
      std::printf("%s\n", infoJson(asset, ms).dump(2).c_str());
    else
      printInfo(asset, ms);
    return kExitOk;
  }
  try {
    writeGlb(asset, out);
  } catch (const std::exception& e) {
    printError(e.what());
    return kExitFailure;
  }
  std::error_code ec;
  const auto bytes = fs::file_size(out, ec);
  std::printf("wrote %s: %zu parts, %zu triangles, %zu blendshapes, %.2f MB; units %s\n", out.c_str(),
              asset.parts.size(), triangleCount(asset), asset.morphNames.size(), double(bytes) / 1e6,
              unitsLine(asset).c_str());
  return kExitOk;
}

}  // namespace eyetooth
