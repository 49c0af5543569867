// importMesh: the file checks every format shares, units, and dispatch to the OBJ
// (mesh_import_obj.cpp) and glTF (mesh_import_gltf.cpp) readers.
#include "render/core/mesh_import.h"

#include <fcntl.h>
#include <lzma.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <utility>

#include "render/core/mesh_import_internal.h"

namespace fs = std::filesystem;

namespace eyetooth {

const char* meshUnitsName(MeshUnits u) {
  switch (u) {
    case MeshUnits::Auto:
      return "auto";
    case MeshUnits::Millimetres:
      return "mm";
    case MeshUnits::Centimetres:
      return "cm";
    case MeshUnits::Metres:
      return "m";
    case MeshUnits::Inches:
      return "in";
  }
  return "auto";
}

double millimetresPer(MeshUnits u) {
  switch (u) {
    case MeshUnits::Auto:
      return 0.0;
    case MeshUnits::Millimetres:
      return 1.0;
    case MeshUnits::Centimetres:
      return 10.0;
    case MeshUnits::Metres:
      return 1000.0;
    case MeshUnits::Inches:
      return 25.4;
  }
  return 0.0;
}

bool parseMeshUnits(const std::string& name, MeshUnits& out) {
  for (MeshUnits u :
       {MeshUnits::Auto, MeshUnits::Millimetres, MeshUnits::Centimetres, MeshUnits::Metres, MeshUnits::Inches})
    if (name == meshUnitsName(u)) {
      out = u;
      return true;
    }
  return false;
}

namespace meshio {

void fail(const std::string& path, const std::string& what) { throw MeshImportError("'" + path + "': " + what); }

bool endsWithNoCase(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i]) return false;
  return true;
}

MeshBytes& MeshBytes::operator=(MeshBytes&& o) noexcept {
  if (this != &o) {
    if (map_) munmap(const_cast<char*>(map_), mapSize_);
    owned_ = std::move(o.owned_);
    map_ = std::exchange(o.map_, nullptr);
    mapSize_ = std::exchange(o.mapSize_, 0);
  }
  return *this;
}

MeshBytes::~MeshBytes() {
  if (map_) munmap(const_cast<char*>(map_), mapSize_);
  map_ = nullptr;
}

MeshBytes MeshBytes::read(const std::string& path, size_t maxBytes) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) fail(path, "no such file");
  if (fs::is_directory(st)) fail(path, "is a directory, not a mesh file");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(path, std::string("cannot read: ") + std::strerror(errno));
  struct stat sb {};
  if (::fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode)) {
    ::close(fd);
    fail(path, "is not a regular file");
  }
  const size_t size = size_t(sb.st_size);
  if (size > maxBytes) {
    ::close(fd);
    fail(path, "file is " + std::to_string(size) + " bytes, over the limit of " + std::to_string(maxBytes));
  }
  MeshBytes b;
  if (size > 0) {
    void* m = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    if (m != MAP_FAILED) {
      ::madvise(m, size, MADV_SEQUENTIAL);
      b.map_ = static_cast<const char*>(m);
      b.mapSize_ = size;
    } else {  // e.g. a file system without mmap: read it
      b.owned_.resize(size);
      size_t done = 0;
      while (done < size) {
        const ssize_t n = ::read(fd, b.owned_.data() + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
          ::close(fd);
          fail(path, "read failed");
        }
        done += size_t(n);
      }
    }
  }
  ::close(fd);
  return b;
}

bool isXz(std::string_view b) {
  return b.size() >= 6 && std::memcmp(b.data(),
                                      "\xFD"
                                      "7zXZ\0",
                                      6) == 0;
}

std::string decompressXz(const std::string& path, std::string_view compressed, size_t maxBytes) {
  lzma_stream strm = LZMA_STREAM_INIT;
  if (lzma_stream_decoder(&strm, uint64_t(256) << 20, LZMA_CONCATENATED) != LZMA_OK)
    fail(path, "cannot start the xz decoder");
  std::string out;
  out.resize(std::min<size_t>(std::max<size_t>(compressed.size() * 4, 1 << 16), maxBytes));
  strm.next_in = reinterpret_cast<const uint8_t*>(compressed.data());
  strm.avail_in = compressed.size();
  size_t done = 0;
  lzma_ret r = LZMA_OK;
  while (true) {
    if (done == out.size()) {
      if (out.size() >= maxBytes) {
        lzma_end(&strm);
        fail(path, "decompresses to more than " + std::to_string(maxBytes) + " bytes");
      }
      out.resize(std::min(out.size() * 2, maxBytes));
    }
    strm.next_out = reinterpret_cast<uint8_t*>(&out[done]);
    strm.avail_out = out.size() - done;
    r = lzma_code(&strm, LZMA_FINISH);
    done = out.size() - strm.avail_out;
    if (r == LZMA_STREAM_END) break;
    if (r != LZMA_OK) {
      lzma_end(&strm);
      fail(path, r == LZMA_DATA_ERROR || r == LZMA_FORMAT_ERROR || r == LZMA_BUF_ERROR
                     ? "not valid xz data (corrupt or truncated)"
                     : "xz decoding failed (error " + std::to_string(int(r)) + ")");
    }
  }
  lzma_end(&strm);
  out.resize(done);
  return out;
}

MeshUnits guessUnits(double extent) {
  // A head is ~0.25 m = 25 cm = 250 mm (= 10 in, which reads as centimetres).
  if (extent < 3.0) return MeshUnits::Metres;
  if (extent < 100.0) return MeshUnits::Centimetres;
  return MeshUnits::Millimetres;
}

void makePartNamesUnique(std::vector<ImportedPart>& parts) {
  std::map<std::string, int> seen;
  for (const ImportedPart& p : parts) seen[p.name] = 0;
  std::map<std::string, int> count;
  for (ImportedPart& p : parts) {
    const int n = ++count[p.name];
    if (n == 1) continue;
    std::string name;
    for (int k = n;; ++k) {
      name = p.name + "#" + std::to_string(k);
      if (!seen.count(name)) break;
    }
    seen[name] = 0;
    p.name = name;
  }
}

}  // namespace meshio

ImportedAsset importMesh(const std::string& path, const MeshImportOptions& options) {
  using namespace meshio;
  if (options.subdivisionLevels < 0 || options.subdivisionLevels > 3)
    fail(path, "subdivision level " + std::to_string(options.subdivisionLevels) + " is out of range 0..3");
  ImportedAsset asset;
  if (endsWithNoCase(path, ".obj") || endsWithNoCase(path, ".obj.xz")) {
    asset = importObj(path, options);
  } else if (endsWithNoCase(path, ".gltf") || endsWithNoCase(path, ".glb")) {
    asset = importGltf(path, options);
  } else {
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(path, "no such file");
    const std::string ext = fs::path(path).extension().string();
    fail(path, "unknown mesh file extension '" + ext + "' (use .obj, .obj.xz, .gltf or .glb)");
  }
  size_t triangles = 0;
  for (const ImportedPart& p : asset.parts) triangles += p.mesh.indices.size() / 3;
  if (triangles > options.maxTriangles)
    fail(path,
         std::to_string(triangles) + " triangles, more than the limit of " + std::to_string(options.maxTriangles));
  if (asset.parts.empty()) fail(path, "no triangles left (every group was empty or degenerate)");
  return asset;
}

}  // namespace eyetooth
