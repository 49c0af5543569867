#include "render/gl/scene.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <glm/gtc/type_ptr.hpp>
#include <memory>
#include <vector>

#include <Imath/half.h>

#include "render/core/mesh_preview.h"
#include "render/core/eye_textures.h"
#include "render/core/params.h"
#include "render/gl/shader_program.h"
#include "shaders/common_constants.h"

namespace eyetooth {

void bindObjectTransform(ShaderProgram& prog, const SceneObject& o) {
  if (o.twoSided) glDisable(GL_CULL_FACE);
  else glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(glm::determinant(glm::mat3(o.model)) < 0.0f ? GL_CW : GL_CCW);
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(o.model)));
  const glm::mat4 modelInverse = glm::inverse(o.model);
  glUniformMatrix4fv(prog.uniform("u_model"), 1, GL_FALSE, glm::value_ptr(o.model));
  glUniformMatrix4fv(prog.uniform("u_modelInverse"), 1, GL_FALSE, glm::value_ptr(modelInverse));
  glUniformMatrix3fv(prog.uniform("u_normalMatrix"), 1, GL_FALSE, glm::value_ptr(normalMatrix));
}

namespace {

// True when every value is an 8-bit code c / 255 (what the PNG and JPEG readers produce from
// 8-bit files): such an image is exactly an RGBA8 texture.
bool isEightBit(const Image& img) {
  for (const float v : img.pixels) {
    if (!(v >= 0.0f && v <= 1.0f)) return false;
    if (float(int(v * 255.0f + 0.5f)) / 255.0f != v) return false;
  }
  return true;
}

// The next mip level of an RGBA image: each texel the mean of a 2x2 block (GL's box filter for
// even sizes; an odd size's last row or column is dropped), at least 1x1.
Image halveRgba(const Image& src) {
  const int w = std::max(1, src.width / 2), h = std::max(1, src.height / 2);
  Image dst(w, h, 4, Image::Uninitialized{});
  for (int y = 0; y < h; ++y) {
    const int y0 = std::min(2 * y, src.height - 1), y1 = std::min(2 * y + 1, src.height - 1);
    for (int x = 0; x < w; ++x) {
      const int x0 = std::min(2 * x, src.width - 1), x1 = std::min(2 * x + 1, src.width - 1);
      const float *a = src.at(x0, y0), *b = src.at(x1, y0), *c = src.at(x0, y1), *d = src.at(x1, y1);
      float* o = dst.at(x, y);
      for (int k = 0; k < 4; ++k) o[k] = 0.25f * ((a[k] + b[k]) + (c[k] + d[k]));
    }
  }
  return dst;
}

}  // namespace

// A texture's levels from a CPU image (row 0 at the top -> GL's bottom row): RGBA8 when the
// image holds 8-bit codes (the baked maps, artists' PNGs: the same texel values as a float
// upload, half the memory of RGBA16F, and llvmpipe's fast 8-bit sampling path), else RGBA16F.
// The mip levels are made here from the float image, not by glGenerateTextureMipmap: llvmpipe
// compiles a blit shader per texture format the first time it generates mipmaps, 50-70 ms of
// every still for each of the two formats.
PreparedTexture prepareTexture(const Image& img) {
  PreparedTexture t;
  t.width = img.width;
  t.height = img.height;
  t.bytes = isEightBit(img);
  int levels = 1;
  for (int d = std::max(img.width, img.height); d > 1; d /= 2) ++levels;
  t.levels.resize(size_t(levels));
  // Each level flipped (GL's rows go bottom up) and converted to the texture's own format in one
  // pass, so the driver copies instead of converting (perf: the float staging copy and its
  // conversion were a fifth of a small still's CPU). Half rounds to nearest even, as the GL's own
  // conversion; 8-bit codes round to nearest, as the GL's.
  Image next;
  for (int level = 0; level < levels; ++level) {
    const Image& m = level == 0 ? img : next;
    const size_t row = size_t(m.width) * 4;
    std::vector<uint8_t>& out = t.levels[size_t(level)];
    out.resize(row * size_t(m.height) * (t.bytes ? 1 : 2));
    if (t.bytes) {
      for (int y = 0; y < m.height; ++y) {
        const float* src = m.pixels.data() + size_t(m.height - 1 - y) * row;
        uint8_t* dst = out.data() + size_t(y) * row;
        for (size_t i = 0; i < row; ++i) dst[i] = uint8_t(std::clamp(src[i], 0.0f, 1.0f) * 255.0f + 0.5f);
      }
    } else {
      for (int y = 0; y < m.height; ++y) {
        const float* src = m.pixels.data() + size_t(m.height - 1 - y) * row;
        uint16_t* dst = reinterpret_cast<uint16_t*>(out.data()) + size_t(y) * row;
        for (size_t i = 0; i < row; ++i) dst[i] = Imath::half(src[i]).bits();
      }
    }
    if (level + 1 < levels) next = halveRgba(m);
  }
  return t;
}

Texture2D uploadTexture(const PreparedTexture& t, GLenum wrapS) {
  Texture2D tex(t.bytes ? GL_RGBA8 : GL_RGBA16F, t.width, t.height, int(t.levels.size()));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  int w = t.width, h = t.height;
  for (size_t level = 0; level < t.levels.size(); ++level) {
    glTextureSubImage2D(tex.id(), GLint(level), 0, 0, w, h, GL_RGBA, t.bytes ? GL_UNSIGNED_BYTE : GL_HALF_FLOAT,
                        t.levels[level].data());
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
  }
  glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_S, wrapS);
  // GL_TEXTURE_MAX_ANISOTROPY follows shading.texture_anisotropy: set by the surface pass.
  return tex;
}

namespace {

// The per-vertex data a part's model derives from its geometry (ET_ATTR_PART_DATA): lash strand
// coordinates, the tongue island of a gums part, loaded teeth's crown layout; empty for the others.
std::vector<glm::vec4> partData(const SceneParts& sp, const ScenePart& p) {
  if (p.model == ShadingModel::Eyelashes) {
    const glm::vec3 front = glm::normalize(glm::mat3(glm::inverse(p.transform)) * sp.faceFront);
    return lashStrandCoordinates(*p.mesh, front);
  }
  if (p.model == ShadingModel::Teeth && !p.mesh->layoutUvs.empty()) {
    std::vector<glm::vec4> d(p.mesh->layoutUvs.size());
    for (size_t i = 0; i < d.size(); ++i) d[i] = glm::vec4(p.mesh->layoutUvs[i], 0.0f, 0.0f);
    return d;
  }
  if (p.model == ShadingModel::Gums && p.dentition >= 0 && !sp.dentitions[size_t(p.dentition)].proceduralUv) {
    std::vector<const MeshData*> teeth;
    for (const ScenePart& q : sp.parts)
      if (q.model == ShadingModel::Teeth && q.dentition == p.dentition && q.mesh) teeth.push_back(q.mesh.get());
    return tongueMask(*p.mesh, sp.dentitions[size_t(p.dentition)], teeth);
  }
  return {};
}

// A part's texture read and prepared (any thread). One that cannot be made stands in as a
// checker with a warning, as a missing file does (loadTextureOrChecker): in the background the
// rest of its set still arrives (a failed job is not asked for again).
PreparedTexture readPartTexture(const SceneAssets::TextureLoader& loader, const TextureRef& ref) {
  std::string warning;
  PreparedTexture t;
  try {
    t = prepareTexture(loader(ref, warning));
  } catch (const std::exception& e) {
    warning = "'" + ref.path + "': " + e.what() + "; using a checker";
    t = prepareTexture(missingTextureChecker());
  }
  t.warning = warning;
  return t;
}

glm::vec4 uvBounds(const MeshData& m) {
  if (m.uvs.empty()) return {0, 0, 1, 1};
  glm::vec2 lo(1e30f), hi(-1e30f);
  for (const glm::vec2& uv : m.uvs) lo = glm::min(lo, uv), hi = glm::max(hi, uv);
  return {lo.x, lo.y, hi.x, hi.y};
}

}  // namespace

SceneAssets::SceneAssets() = default;
SceneAssets::~SceneAssets() = default;

Scene SceneAssets::build(const Look& look, bool takeTextures, bool waitForMissing) {
  const SceneParts& sp = builder_.build(look);
  parts_ = &sp;
  complete_ = true;
  Scene scene;
  scene.parts = &sp;
  scene.faceFront = sp.faceFront;

  // Generated eye textures, for every part shaded by eye.frag.
  const bool anyEye = std::any_of(sp.parts.begin(), sp.parts.end(), [](const ScenePart& p) { return p.eye >= 0; });
  if (anyEye) {
    const int size = look.i(P::eye_texture_size);
    IrisTextureParams ip{IrisColor(look.i(P::iris_color)), uint32_t(look.i(P::iris_seed)), size};
    ScleraTextureParams scp{uint32_t(look.i(P::sclera_seed)), look.f(P::sclera_vascularity), size};
    // Inline, or through the background job while the previous texture stays up (none yet: the
    // job is waited for unless !waitForMissing).
    auto update = [&](const std::string& key, std::string& current, Texture2D& tex, BackgroundJob<PreparedTexture>& job,
                      std::function<Image()> make, GLenum wrap) {
      if (key == current) return;
      if (!backgroundTextures_) {
        tex = uploadTexture(prepareTexture(make()), wrap);
        current = key;
        ++textureGeneration_;
        return;
      }
      job.request(key, [make = std::move(make)] { return prepareTexture(make()); });
      const bool missing = !tex.id();
      if (!takeTextures && !missing) return;
      if (missing && waitForMissing) job.wait();
      if (std::optional<PreparedTexture> t = job.take()) {  // the latest request's: always `key`
        tex = uploadTexture(*t, wrap);
        current = key;
        ++textureGeneration_;
      } else if (missing) {
        if (!job.error().empty()) throw std::runtime_error(job.error());
        complete_ = false;
      }
    };
    update(ip.key(), irisKey_, iris_, irisJob_, [ip] { return cachedIrisTexture(ip); }, GL_REPEAT);
    update(scp.key(), scleraKey_, sclera_, scleraJob_, [scp] { return cachedScleraTexture(scp); }, GL_CLAMP_TO_EDGE);
  }

  // The parts' texture files: each read once (a file's key carries its modification time, so a
  // re-bake into the same folder is read again). In the background, the missing ones together.
  auto textureKey = [](const TextureRef& ref) {
    std::error_code ec;
    return ref.path.empty() ? "embedded:" + std::to_string(uintptr_t(ref.image.get()))
                            : ref.path + "|" + std::to_string(std::filesystem::last_write_time(ref.path, ec)
                                                                  .time_since_epoch()
                                                                  .count());
  };
  std::vector<std::pair<std::string, TextureRef>> missingTextures;
  std::map<const TextureRef*, std::string> keyOf;  // for the binding below
  for (const ScenePart& p : sp.parts) {
    if (!p.visible || !p.mesh || shadingModelInfo(p.model).blend == BlendMode::None) continue;
    for (const auto& [slotName, ref] : p.textures) {
      if (!findTextureSlot(p.model, slotName)) continue;
      const std::string& key = keyOf[&ref] = textureKey(ref);
      if (textures_.count(key)) continue;
      if (std::any_of(toUpload_.begin(), toUpload_.end(), [&](const auto& u) { return u.first == key; })) {
        complete_ = false;  // read, its upload waits for a later build
        continue;
      }
      if (!backgroundTextures_) {
        const PreparedTexture t = readPartTexture(loader_, ref);
        textures_.emplace(key, GpuTexture{uploadTexture(t, GL_REPEAT), t.warning});
      } else if (std::none_of(missingTextures.begin(), missingTextures.end(), [&](const auto& m) { return m.first == key; })) {
        missingTextures.emplace_back(key, ref);
      }
    }
  }
  if (!missingTextures.empty()) {
    std::string jobKey;
    for (const auto& m : missingTextures) jobKey += m.first + "\n";
    partTexturesJob_.requestStoppable(jobKey, [missingTextures, loader = loader_](const auto& superseded) {
      std::vector<std::pair<std::string, PreparedTexture>> out;
      for (const auto& [key, ref] : missingTextures) {
        if (superseded()) break;  // another scene's files were asked for: this result is dropped
        out.emplace_back(key, readPartTexture(loader, ref));
      }
      return out;
    });
    if (waitForMissing) partTexturesJob_.wait();
    if (auto done = partTexturesJob_.take()) {
      for (auto& d : *done) toUpload_.push_back(std::move(d));
    } else {
      if (!partTexturesJob_.error().empty()) throw std::runtime_error(partTexturesJob_.error());
      complete_ = false;
    }
  }
  // The uploads of what the worker read: all of them for a frame, else (a budget above 0) at
  // least one and as many as fit uploadBudgetMs_ (a new head's 4K maps: ~30-60 ms each on
  // llvmpipe), the rest later.
  if (!toUpload_.empty()) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    size_t n = 0;
    while (n < toUpload_.size() &&
           (waitForMissing || (uploadBudgetMs_ > 0.0 && n == 0) ||
            std::chrono::duration<double, std::milli>(Clock::now() - start).count() < uploadBudgetMs_)) {
      auto& [key, t] = toUpload_[n++];
      textures_[key] = GpuTexture{uploadTexture(t, GL_REPEAT), t.warning};
    }
    toUpload_.erase(toUpload_.begin(), toUpload_.begin() + std::ptrdiff_t(n));
    if (n > 0) ++textureGeneration_;
    if (!toUpload_.empty()) complete_ = false;
  }

  for (auto& [key, m] : meshes_) m.used = false;
  textureWarnings_.clear();
  for (const ScenePart& p : sp.parts) {
    const ShadingModelInfo& info = shadingModelInfo(p.model);
    if (!p.visible || !p.mesh || info.blend == BlendMode::None) continue;
    const auto meshKey = std::make_pair(p.mesh.get(), p.model);
    auto it = meshes_.find(meshKey);
    if (it == meshes_.end()) {
      GpuPart g;
      g.cpu = p.mesh;
      const std::vector<glm::vec4> data = partData(sp, p);
      g.gpu = GpuMesh(*p.mesh, data.empty() ? nullptr : &data);
      g.uvRect = uvBounds(*p.mesh);
      if (p.model == ShadingModel::EyeOcclusion) g.rim = occlusionRim(*p.mesh);
      it = meshes_.emplace(meshKey, std::move(g)).first;
    }
    it->second.used = true;
    SceneObject o;
    o.mesh = &it->second.gpu;
    o.model = p.transform;
    o.material = info.materialId;
    o.previewable = modelTakesPreview(p.model);
    o.fragmentShader = info.shader;
    o.group = info.group;
    o.blend = info.blend;
    o.uvRect = it->second.uvRect;
    o.overEyesOnly = info.overEyesOnly;
    if (!it->second.rim.empty()) o.rim = &it->second.rim;
    // Lash cards and the tear film are single sheets whose shaders face their normal to the camera.
    o.twoSided = p.model == ShadingModel::Eyelashes || p.model == ShadingModel::TearFilm;
    o.castsShadow = info.blend == BlendMode::Opaque && info.castsShadow;
    if (p.eye >= 0) {
      o.eye = &sp.eyes[size_t(p.eye)];
      o.textures = {{ET_TEX_IRIS, iris_.id(), TextureFilter::Shader}, {ET_TEX_SCLERA, sclera_.id()}};  // the polar iris: eye.frag filters it
    }
    if (p.dentition >= 0) o.dentition = &sp.dentitions[size_t(p.dentition)];
    for (const auto& [slotName, ref] : p.textures) {
      const TextureSlot* slot = findTextureSlot(p.model, slotName);
      if (!slot) continue;
      auto t = textures_.find(keyOf.at(&ref));
      if (t == textures_.end()) continue;  // still being read (complete_ is false)
      if (!t->second.warning.empty()) textureWarnings_.push_back("part " + p.name + ": " + t->second.warning);
      o.textures.push_back({slot->unit, t->second.tex.id(), slot->filter});
    }
    scene.objects.push_back(std::move(o));
  }
  for (const SceneEye& e : sp.eyes) scene.pupilProbes.push_back(e.apex);
  // Drop GPU meshes no part uses any more (an old blendshape state, a previous file).
  for (auto it = meshes_.begin(); it != meshes_.end();) it = it->second.used ? std::next(it) : meshes_.erase(it);
  // Opaque parts first, then the overlays that blend onto them: darkening shells, then wet layers,
  // so a tear film's reflection is not darkened by the occlusion shell under which it lies.
  auto order = [](BlendMode m) { return m == BlendMode::Opaque ? 0 : m == BlendMode::Multiply ? 1 : 2; };
  std::stable_sort(scene.objects.begin(), scene.objects.end(), [&](const SceneObject& a, const SceneObject& b) {
    return order(a.blend) < order(b.blend);
  });
  return scene;
}

}  // namespace eyetooth
