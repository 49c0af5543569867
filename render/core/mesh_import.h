// Loading heads: OBJ + MTL (tinyobjloader) and glTF 2.0 .gltf/.glb (tinygltf) into
// parts of MeshData in millimetres (+y up, the face towards +z), with their
// materials, texture references and blendshapes. GL-free: the renderer, the
// baker and the path tracer share it. docs/HEADS.md describes the conventions.
#pragma once
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/core/image.h"
#include "render/core/mesh_data.h"

namespace eyetooth {

// Length unit of a mesh file (scene.units). glTF is metres by definition; OBJ has no
// unit, so Auto guesses one from the size of the mesh (a head is about 0.25 m tall).
enum class MeshUnits { Auto, Millimetres, Centimetres, Metres, Inches };
const char* meshUnitsName(MeshUnits u);   // "auto", "mm", "cm", "m", "in"
double millimetresPer(MeshUnits u);       // 1, 10, 1000, 25.4 (Auto: 0)
// The inverse of meshUnitsName; false for an unknown name.
bool parseMeshUnits(const std::string& name, MeshUnits& out);

// Largest accepted triangle count of one file, after triangulation and subdivision.
constexpr size_t kMaxMeshTriangles = 10'000'000;

struct MeshImportOptions {
  MeshUnits units = MeshUnits::Auto;
  int subdivisionLevels = 0;      // Catmull-Clark levels (OpenSubdiv), 0..3; best on quads (triangles work)
  // OBJ only: a folder of OBJs with the base mesh's vertex count, one blendshape each
  // (name = file name without .obj / .obj.xz). "" = none.
  std::string blendshapeDir;
  size_t maxTriangles = kMaxMeshTriangles;
};

class MeshImportError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;  // one line, names the file (and the element at fault)
};

// A texture slot of a material: an external file (absolute path, resolved against the
// mesh file's folder) or an image decoded from the file itself (glb / data URI).
struct TextureRef {
  std::string path;                     // "" when embedded or absent
  // Embedded, decoded: float RGBA holding the file's values as readImage() does (PNG/JPEG
  // 8-bit values / 255, i.e. sRGB-encoded colour or raw data such as normals — the slot
  // decides; EXR/HDR linear). A checker when the embedded bytes could not be decoded.
  std::shared_ptr<const Image> image;
  bool present() const { return !path.empty() || image != nullptr; }
};

struct ImportedMaterial {
  std::string name;                       // MTL newmtl / glTF material name
  glm::vec3 baseColor{0.8f};              // Kd / baseColorFactor, linear
  TextureRef baseColorTexture;            // map_Kd / baseColorTexture
  TextureRef normalTexture;               // bump / norm / normalTexture
  TextureRef specularTexture;             // map_Ks / KHR_materials_specular or metallicRoughness
};

struct ImportedPart {
  std::string name;          // OBJ: the material's name (one part per usemtl of each object);
                             // glTF: node name, plus "/<material>" when a mesh has several primitives
  std::string materialName;  // "" if none
  int material = -1;         // index into ImportedAsset::materials, -1 none
  MeshData mesh;             // millimetres; normals, uvs (zeros if absent), tangents always filled
  size_t sourceFaces = 0;    // faces in the file (before triangulation)
};

struct ImportedAsset {
  std::string path;                      // the file loaded
  std::vector<ImportedPart> parts;       // in file order; empty groups are dropped with a warning
  std::vector<ImportedMaterial> materials;
  std::vector<std::string> morphNames;   // blendshape names; MorphTarget::target indexes this
  MeshUnits units = MeshUnits::Millimetres;  // the unit used (never Auto)
  bool unitsGuessed = false;             // true when Auto chose `units` from the size
  double extentInFileUnits = 0.0;        // largest bounding-box side, in the file's own units
  std::vector<std::string> warnings;     // one line each: dropped zero-area triangles, missing textures, ...
};

// Throws MeshImportError: missing/unreadable file, not a mesh, an index out of range,
// NaN/inf values, a blendshape whose vertex count differs (both counts named), more
// than maxTriangles, an unsupported extension. Never crashes on malformed input.
// Normals: the file's, else computed (angle-weighted). OBJ: smoothing groups split
// normals; group 0 (`s off`) is flat only in a file that has `s` statements (a file
// without any is smooth); UV seams never split them. glTF without normals: flat, as
// the glTF spec asks. Blendshape deltas keep the vertices that move more than 1e-6 of
// the mesh's extent (OBJ) or whose delta is non-zero (glTF), plus the neighbours whose
// normals change. Benchmarks: time this call (docs/HEADS.md, writeBenchmarkObj).
ImportedAsset importMesh(const std::string& path, const MeshImportOptions& options = {});

// Writes the asset as one binary glTF (metres, as glTF requires): one mesh per part,
// one primitive each, its material by name (base colour), embedded normals and UVs,
// blendshapes as morph targets with SPARSE accessors (only the vertices they move)
// and the target names in mesh.extras.targetNames. Written atomically.
// importMesh(writeGlb(a)) reproduces parts, names, materials and morphs. Textures are
// not written. Throws std::runtime_error naming the file.
void writeGlb(const ImportedAsset& asset, const std::string& path);

// A UV-sphere OBJ (v, vt, vn, quads; radius 12 cm) with at least `triangles` triangles
// once triangulated, for load-time benchmarks. Throws std::runtime_error naming the file.
void writeBenchmarkObj(const std::string& path, size_t triangles);

// Angle-weighted vertex normals. Triangles share a normal at a vertex only when
// they share the vertex index; use `smoothKey` (same size as positions, or empty)
// to weld vertices split by UV seams: vertices with the same key are averaged together.
void computeNormals(MeshData& mesh, const std::vector<uint32_t>& smoothKey = {});
// Per-vertex tangents from UVs (Lengyel's method, Gram-Schmidt against the normal,
// w = handedness); vertices without usable UVs get any unit tangent perpendicular to n.
void computeTangents(MeshData& mesh);

// An image for a texture slot: the embedded image, or the file if it is a readable
// PNG/JPEG/EXR/HDR; else a magenta/black checker, with `warning` naming the file and why.
Image loadTextureOrChecker(const TextureRef& ref, std::string& warning);
// The magenta/black checker that stands in for a missing or unreadable texture.
Image missingTextureChecker();

}  // namespace eyetooth
