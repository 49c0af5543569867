// eyetooth compare A B: how far one image is from another (issue #13: the GL renderer against
// the path-traced reference), over the image and per material — MAE, RMSE, max |A−B| and SSIM
// (definitions: render/core/image_metrics.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "app/cli_args.h"
#include "app/commands.h"
#include "render/core/image.h"
#include "render/core/image_metrics.h"
#include "render/core/params.h"
#include "render/core/shading_models.h"

using json = nlohmann::ordered_json;

namespace eyetooth {

namespace {

// The material AOV's channel in EXR frames (app/export/frame_encoder.h).
constexpr const char* kMaterialChannel = "material.R";

const char* kUsage =
    "usage: eyetooth compare A B [--mask material=NAME]... [--mask-from a|b] [--exposure STOPS]\n"
    "                            [--json] [--diff OUT.exr|OUT.png]\n\n"
    "Compares image A with image B (the reference) over the whole image, the foreground and each\n"
    "material of the material layer (material.R, the AOV that render and turntable EXRs hold):\n"
    "pixels, mean absolute error and RMSE over R, G, B of the linear values, the largest |A-B|,\n"
    "and SSIM (Wang et al. 2004) on the display luma (x 2^exposure, ACES filmic, sRGB). EXR and HDR\n"
    "are linear; PNG and JPEG are display images, decoded from sRGB to linear for the errors, their\n"
    "SSIM on the file's own values.\n"
    "A and B must be the same size and of one kind (both linear or both display).\n"
    "Exit status: 0 compared, 1 the diff image could not be written, 2 bad usage or input.\n\n";

std::vector<cli::OptionSpec> specs() {
  return cli::join({
      cli::group("Regions", {
          {"mask", "material=NAME", "Report only these materials (NAME: a shading model)", true},
          {"mask-from", "a|b", "Whose material layer defines the regions (default a)"},
      }),
      cli::group("Metrics", {
          {"exposure", "STOPS", "Exposure before the tone curve for SSIM, linear inputs only, -32..32 (default 0)"},
      }),
      cli::group("Output", {
          {"json", "", "Print one JSON object instead of the table"},
          {"diff", "FILE", "Write the difference: .exr |A-B| per channel (linear), .png/.jpg false colour"},
      }),
  });
}

struct CompareArgs {
  std::string a, b;
  std::vector<int> materialIds;  // --mask, in the order given; empty: every material present
  bool maskFromB = false;
  MetricsOptions options;
  bool json = false;
  std::string diff;
};

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// "material=NAME" → its material id, or "" and an error.
std::string parseMask(const std::string& v, std::vector<int>& ids) {
  const std::string prefix = "material=";
  if (v.rfind(prefix, 0) != 0) return "--mask '" + v + "': expected material=NAME";
  const std::string name = v.substr(prefix.size());
  if (auto m = findShadingModel(name)) {
    ids.push_back(shadingModelInfo(*m).materialId);
    return "";
  }
  const std::string hint = suggestName(name, shadingModelNames());
  return "--mask '" + v + "': unknown material" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
         "; one of " + joined(shadingModelNames());
}

std::string parseCompareArgs(const cli::ParsedArgs& p, CompareArgs& out) {
  if (p.positionals.size() != 2) return "expected two images, A and B";
  out.a = p.positionals[0];
  out.b = p.positionals[1];
  for (const std::string& m : p.all("mask"))
    if (auto e = parseMask(m, out.materialIds); !e.empty()) return e;
  const std::string from = p.get("mask-from", "a");
  if (from != "a" && from != "b") return "--mask-from '" + from + "': expected a or b";
  out.maskFromB = from == "b";
  if (p.has("exposure"))
    if (auto e = cli::parseReal("exposure", p.get("exposure"), -32, 32, out.options.exposure); !e.empty()) return e;
  out.json = p.has("json");
  out.diff = p.get("diff");
  if (!out.diff.empty())
    if (auto e = checkWritableImagePath(out.diff); !e.empty()) return "--diff: " + e;
  // Display files hold tone-mapped values: SSIM takes them as they are, and a linear file
  // beside one would be compared before its tone curve with another's after it.
  const bool da = isDisplayKind(imageFileKindFor(out.a)), db = isDisplayKind(imageFileKindFor(out.b));
  if (da != db)
    return "'" + (da ? out.a : out.b) + "' is a display image (PNG/JPEG) and '" + (da ? out.b : out.a) +
           "' is not: compare two linear (EXR) or two display images";
  if (da && p.has("exposure")) return "--exposure applies to linear (EXR/HDR) images only";
  if (da) out.options.display = DisplayTransform::EncodeOnly;
  return "";
}

// A display image's values back to linear light (IEC 61966-2-1), alpha kept.
void decodeDisplay(Image& img) {
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    if (i % size_t(img.channels) == 3) continue;
    const double v = img.pixels[i];
    img.pixels[i] = float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
  }
}

Image readInput(const std::string& path) {
  Image img = readImage(path);
  if (isDisplayKind(imageFileKindFor(path))) decodeDisplay(img);
  return img;
}

std::string sizeOf(const Image& i) { return std::to_string(i.width) + "x" + std::to_string(i.height); }

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json regionJson(const RegionMetrics& r) {
  const ImageMetrics& m = r.metrics;
  json j;
  if (r.materialId >= 0) j["material_id"] = r.materialId;
  j["pixels"] = m.pixels;
  j["nonfinite"] = m.nonFinite;
  j["mae"] = number(m.mae);
  j["rmse"] = number(m.rmse);
  j["max_abs"] = number(m.maxAbs);
  j["relative"] = number(m.relative);
  j["ssim"] = number(m.ssim);
  return j;
}

void printJson(const CompareArgs& c, const Image& a, const std::vector<RegionMetrics>& regions,
               const std::string& materialsFrom) {
  json j;
  j["a"] = c.a;
  j["b"] = c.b;
  j["width"] = a.width;
  j["height"] = a.height;
  j["exposure"] = c.options.exposure;
  j["display"] = c.options.display == DisplayTransform::Filmic ? "filmic" : "srgb";
  j["materials_from"] = materialsFrom.empty() ? json(nullptr) : json(materialsFrom);
  json& r = j["regions"] = json::object();
  for (const RegionMetrics& x : regions) r[x.name] = regionJson(x);
  if (!c.diff.empty()) j["diff"] = c.diff;
  std::printf("%s\n", j.dump(2).c_str());
}

std::string cell(double v, const char* fmt) {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

void printTable(const CompareArgs& c, const Image& a, const std::vector<RegionMetrics>& regions,
                const std::string& materialsFrom) {
  std::printf("A  %s\nB  %s\n", c.a.c_str(), c.b.c_str());
  std::printf("%s, SSIM on %s display luma", sizeOf(a).c_str(),
              c.options.display == DisplayTransform::Filmic ? "filmic" : "sRGB");
  if (c.options.display == DisplayTransform::Filmic) std::printf(" (exposure %g)", c.options.exposure);
  if (materialsFrom.empty())
    std::printf(", no material layer\n\n");
  else
    std::printf(", materials from %s (%s)\n\n", materialsFrom.c_str(), kMaterialChannel);
  std::printf("%-14s %9s %11s %11s %11s %8s\n", "region", "pixels", "MAE", "RMSE", "max|A-B|", "SSIM");
  size_t nonFinite = 0;
  for (const RegionMetrics& r : regions) {
    const ImageMetrics& m = r.metrics;
    std::printf("%-14s %9zu %11s %11s %11s %8s\n", r.name.c_str(), m.pixels, cell(m.mae, "%.6f").c_str(),
                cell(m.rmse, "%.6f").c_str(), cell(m.maxAbs, "%.6f").c_str(), cell(m.ssim, "%.4f").c_str());
    nonFinite = std::max(nonFinite, m.nonFinite);
  }
  if (nonFinite) std::printf("\nnote: %zu pixel(s) with NaN or Inf left out\n", nonFinite);
}

void writeDiff(const CompareArgs& c, const Image& a, const Image& b, const std::vector<RegionMetrics>& regions) {
  if (isDisplayKind(imageFileKindFor(c.diff))) {
    // The ramp's top: the largest error of any reported region, so no reported pixel saturates.
    double scale = 0.0;
    for (const RegionMetrics& r : regions)
      if (std::isfinite(r.metrics.maxAbs)) scale = std::max(scale, r.metrics.maxAbs);
    writeImage(c.diff, falseColourDifference(a, b, scale));
    if (!c.json) std::printf("\nwrote %s (false colour: black 0, white mean |A-B| >= %g)\n", c.diff.c_str(), scale);
  } else {
    writeImage(c.diff, absoluteDifference(a, b));
    if (!c.json) std::printf("\nwrote %s (|A-B| per channel, linear)\n", c.diff.c_str());
  }
}

}  // namespace

int cmdCompare(const std::vector<std::string>& args) {
  cli::ParsedArgs p;
  if (auto e = cli::parseArgs(specs(), args, p, 2); !e.empty()) {
    printError("compare: " + e);
    return kExitUsage;
  }
  if (p.has("help")) {
    std::printf("%s%s", kUsage, cli::formatOptions(specs()).c_str());
    return kExitOk;
  }
  CompareArgs c;
  if (auto e = parseCompareArgs(p, c); !e.empty()) {
    printError("compare: " + e);
    return kExitUsage;
  }
  Image a, b;
  std::optional<Image> materials;
  const std::string& maskFile = c.maskFromB ? c.b : c.a;
  try {
    a = readInput(c.a);
    b = readInput(c.b);
    if (a.width != b.width || a.height != b.height) {
      printError("compare: sizes differ: '" + c.a + "' is " + sizeOf(a) + ", '" + c.b + "' is " + sizeOf(b));
      return kExitUsage;
    }
    if (imageFileKindFor(maskFile) == ImageFileKind::Exr) materials = readImageChannel(maskFile, kMaterialChannel);
  } catch (const std::exception& e) {
    printError(std::string("compare: ") + e.what());
    return kExitUsage;
  }
  if (!c.materialIds.empty() && !materials) {
    printError("compare: --mask: '" + maskFile + "' has no material layer (" + kMaterialChannel +
               "); render it with the material AOV, or take the other file's with --mask-from");
    return kExitUsage;
  }
  const std::vector<RegionMetrics> regions =
      !c.materialIds.empty() ? compareMaterials(a, b, *materials, c.materialIds, c.options)
      : materials            ? compareByMaterial(a, b, *materials, c.options)
                             : std::vector<RegionMetrics>{{"all", -1, compareImages(a, b, {}, c.options)}};
  const std::string materialsFrom = materials ? maskFile : "";
  if (c.json)
    printJson(c, a, regions, materialsFrom);
  else
    printTable(c, a, regions, materialsFrom);
  if (!c.diff.empty()) {
    try {
      writeDiff(c, a, b, regions);
    } catch (const std::exception& e) {
      printError(std::string("compare: ") + e.what());
      return kExitFailure;
    }
  }
  return kExitOk;
}

}  // namespace eyetooth
