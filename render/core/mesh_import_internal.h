// Internals shared by the mesh readers and writer (render/core/mesh_import*.cpp,
// mesh_ops.cpp, mesh_texture.cpp). Not part of the public interface: include
// render/core/mesh_import.h instead.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "render/core/mesh_import.h"

namespace eyetooth::meshio {

// Largest mesh file read into memory (and largest decompressed .obj.xz), bytes.
constexpr size_t kMaxMeshFileBytes = size_t(2) << 30;

// "'path': what" — the one-line message form of every MeshImportError.
[[noreturn]] void fail(const std::string& path, const std::string& what);

// A mesh file's bytes: mapped read-only (no copy, no zero-fill: a quarter of a large OBJ's
// load time), or owned (decompressed .xz). Move-only.
class MeshBytes {
 public:
  MeshBytes() = default;
  explicit MeshBytes(std::string owned) : owned_(std::move(owned)) {}
  MeshBytes(MeshBytes&& o) noexcept { *this = std::move(o); }
  MeshBytes& operator=(MeshBytes&& o) noexcept;
  MeshBytes(const MeshBytes&) = delete;
  MeshBytes& operator=(const MeshBytes&) = delete;
  ~MeshBytes();
  std::string_view view() const { return map_ ? std::string_view(map_, mapSize_) : std::string_view(owned_); }

  // The whole file, or a MeshImportError naming it (missing, a directory, unreadable, too big).
  static MeshBytes read(const std::string& path, size_t maxBytes = kMaxMeshFileBytes);

 private:
  std::string owned_;
  const char* map_ = nullptr;
  size_t mapSize_ = 0;
};

// True when `bytes` start with the xz magic.
bool isXz(std::string_view bytes);
// Decompresses an .xz stream in memory; throws MeshImportError naming `path` on corrupt
// data or when the result would exceed maxBytes.
std::string decompressXz(const std::string& path, std::string_view compressed, size_t maxBytes = kMaxMeshFileBytes);
// Lower-case "file name ends with": ".obj", ".obj.xz", ".gltf", ".glb".
bool endsWithNoCase(const std::string& s, const std::string& suffix);

// Where a part's attributes come from, in millimetres and world space: one OBJ file
// (shared by all its parts) or one glTF primitive.
struct PolySource {
  const std::vector<glm::vec3>* positions = nullptr;  // indexed by PolyFaces::cornerPos
  const std::vector<glm::vec2>* uvs = nullptr;        // indexed by cornerUv (may be null)
  const std::vector<glm::vec3>* normals = nullptr;    // indexed by cornerNormal (may be null)
  struct Target {
    int target = 0;                                          // ImportedAsset::morphNames index
    const std::vector<glm::vec3>* deltaPositions = nullptr;  // indexed like positions
    const std::vector<glm::vec3>* deltaNormals = nullptr;    // indexed like normals, or null
  };
  std::vector<Target> targets;
};

// One part's polygons, before triangulation.
struct PolyFaces {
  std::vector<uint32_t> faceSizes;    // corners per face
  std::vector<uint32_t> cornerPos;    // per corner
  std::vector<int32_t> cornerUv;      // per corner, -1 none
  std::vector<int32_t> cornerNormal;  // per corner, -1 none (any -1 in a part: normals are computed)
  std::vector<uint32_t> faceSmooth;   // per face: smoothing group (0 = flat when flatGroupZero)
  bool flatGroupZero = false;         // OBJ with `s` statements, glTF without normals
};

struct BuildSettings {
  int subdivisionLevels = 0;     // 0..3
  float sparseThreshold = 0.0f;  // mm: a blendshape moves a vertex when |delta| exceeds this
  bool flipWinding = false;      // mirrored node transforms (glTF)
};

// Triangulates, welds, drops degenerate triangles and unused vertices, subdivides,
// computes missing normals, tangents and sparse blendshape deltas into `part.mesh`.
// Counts are added to `degenerate`; a warning is appended for a subdivision failure.
void buildPart(const PolySource& src, const PolyFaces& faces, const BuildSettings& settings, ImportedPart& part,
               size_t& degenerate, std::vector<std::string>& warnings);

// Triangles a part's faces will become (fan triangulation, or 2 * 4^L per corner... after L
// Catmull-Clark levels); used to refuse oversized meshes before any work.
size_t estimateTriangles(const PolyFaces& faces, int subdivisionLevels);

// Decodes an image in memory as the format its bytes show (PNG, JPEG, EXR, HDR), with
// that format's OIIO reader only. Returns false with `why` set otherwise.
bool decodeImageMemory(const unsigned char* data, size_t size, Image& out, std::string& why);
// The magenta/black checker that stands in for a missing or unreadable texture.
Image checkerImage();

// Importers by format (render/core/mesh_import_obj.cpp, mesh_import_gltf.cpp).
ImportedAsset importObj(const std::string& path, const MeshImportOptions& options);
ImportedAsset importGltf(const std::string& path, const MeshImportOptions& options);

// Unit chosen from the largest bounding-box side in file units (a head is ~0.25 m).
MeshUnits guessUnits(double extent);

// Makes part names unique within the asset ("name", "name#2", ...).
void makePartNamesUnique(std::vector<ImportedPart>& parts);

}  // namespace eyetooth::meshio
