// Baked hybrid normal maps (the Virtual Light Stage, render/offline/light_stage.h) on disk:
// a folder of EXR maps and `bake.json` saying what they are, how they were made and which
// texture slot of which part each fills. The renderer side only reads (GL-free, no Embree):
// with bake.use the scene picks the bake of its mesh up — a cached bake for the current
// bake.* parameters first ($cache/eyetooth/bakes/<key>/), else the maps shipped with the ICT
// head (assets/ict-facekit/baked/) — and fills every slot the preset leaves empty.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace eyetooth {

class Look;
struct SceneParts;

// Bump when the bake's output changes for the same inputs: old cache entries stop matching.
constexpr int kBakeVersion = 1;
constexpr const char* kBakeManifestName = "bake.json";

struct BakedPart {
  std::string part;                              // the part's name in the scene
  std::string model;                             // shading model it was baked as
  std::map<std::string, std::string> textures;   // slot -> absolute path
  std::string uniform;                           // the uniform-light image (absolute path; not a slot)
};

struct BakeManifest {
  std::string dir;
  std::string key;          // bakeKey() of the inputs
  std::string meshIdentity; // what was baked
  std::vector<BakedPart> parts;
  const BakedPart* find(const std::string& part) const;
};

// Reads DIR/bake.json; nullopt with *error set (one line naming the file) when it is absent or bad.
std::optional<BakeManifest> readBakeManifest(const std::string& dir, std::string* error = nullptr);

// What the look's scene is made of, for the cache key: the mesh file (path, size, mtime) or
// the generator and its parameters, and the pose (blendshape weights): a bake captures the mouth
// as it is open or closed.
std::string bakeMeshIdentity(const Look& look);
// Hex key of (mesh identity, bake.* parameters except bake.use, kBakeVersion).
std::string bakeKey(const Look& look);

// $EYETOOTH_CACHE_DIR/bakes, $XDG_CACHE_HOME/eyetooth/bakes or ~/.cache/eyetooth/bakes; "" if none.
std::string bakeCacheDir();
// The cache folder of the look's bake (bakeCacheDir()/bakeKey()).
std::string bakeCachePath(const Look& look);
// The ICT head's shipped bake (assets/ict-facekit/baked), resolved like defaultHeadPath().
std::string shippedBakeDir();

// With bake.use: finds the look's bake (cache, then shipped for the default head) and sets the
// textures of each baked part's empty slots. Records what it used in scene.bakeNote.
void attachBakedMaps(const Look& look, SceneParts& scene);

}  // namespace eyetooth
