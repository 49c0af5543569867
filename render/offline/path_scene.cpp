// The path tracer's construction (path_tracer_impl.h): the scene's rays and lash cards, lights,
// environment, scattering media, per-part materials and the eyes' textures and pupil.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "render/core/eye_textures.h"
#include "render/core/mesh_import.h"
#include "render/core/part_geometry.h"
#include "render/core/pupil.h"
#include "render/core/shading.h"
#include "render/offline/media.h"
#include "render/offline/path_tracer_impl.h"

namespace eyetooth {

// ---- construction ---------------------------------------------------------------------------------

int PathSettings::threadCount() const {
  return threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
}

namespace {

// The parts the tracer intersects as meshes: opaque visible parts except the eyeballs (analytic
// here) and the lash cards; the tear film as a thin coat.
bool tracedAsMesh(const ScenePart& p) {
  if (p.eye >= 0) return false;
  if (p.model == ShadingModel::TearFilm || p.model == ShadingModel::Cornea) return p.visible && p.mesh;
  return occludesInOfflineRender(p);
}

}  // namespace

PathTracer::PathTracer(const SceneParts& scene, const Look& look, int width, int height, const PathSettings& settings,
                       const EnvironmentMap* environment)
    : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  if (width <= 0 || height <= 0) throw std::runtime_error("path tracer: image size must be positive");
  I.look = look;
  I.settings = settings;
  I.w = width;
  I.h = height;
  I.camera = Camera::fromLook(look);
  I.camForward = glm::normalize(dvec3(I.camera.target - I.camera.position));
  I.exposure = std::exp2(double(look.f(P::post_exposure)));
  auto isLashCard = [](const ScenePart& p) {
    return p.model == ShadingModel::Eyelashes && p.eye < 0 && p.visible && p.mesh && !p.mesh->indices.empty();
  };
  I.lashParams = LashStrandParams::fromLook(look);
  I.skinConstants = materialConstants(look, "skin");
  for (size_t i = 0; i < scene.parts.size(); ++i) {
    const ScenePart& p = scene.parts[i];
    if (!isLashCard(p)) continue;
    // As render/gl/scene.cpp's partData: the face front in the part's object space.
    const glm::vec3 front = glm::normalize(glm::mat3(glm::inverse(p.transform)) * scene.faceFront);
    I.lashCards[int(i)] = {p.mesh, lashStrandCoordinates(*p.mesh, front)};
  }
  // Lash cards count only where a strand is: a ray is a point, so with a tiny footprint the
  // coverage is 1 on a strand and 0 beside it.
  Impl* impl = impl_.get();
  RayScene::HitFilter onStrand = [impl](int part, int prim, const glm::vec2& bary) {
    const Impl::LashCards& cards = impl->lashCards.at(part);
    const uint32_t* tri = &cards.mesh->indices[3 * size_t(prim)];
    const float b0 = 1.0f - bary.x - bary.y;
    const glm::vec4 c = b0 * cards.coords[tri[0]] + bary.x * cards.coords[tri[1]] + bary.y * cards.coords[tri[2]];
    return lashCoverage(c, glm::vec2(1e-3f), impl->lashParams) >= 0.5f;
  };
  auto traced = [&](const ScenePart& p) { return tracedAsMesh(p) || isLashCard(p); };
  if (std::any_of(scene.parts.begin(), scene.parts.end(), traced))
    I.rays = std::make_unique<RayScene>(scene, traced, isLashCard, onStrand);
  const dvec3 lo(scene.extentMin), hi(scene.extentMax);
  const double extent = std::max(glm::length(hi - lo), 1e-3);
  I.eps = extent * 2e-6;
  I.eyes = scene.eyes;
  I.lights = tracerLights(look, 0.5 * (lo + hi));

  I.envOn = look.b(P::env_enabled);
  I.backgroundEnv = look.i(P::background_mode) != 2;
  I.backgroundColor = dvec3(look.v3(P::background_color));
  EnvironmentMap own;
  const Image* equirect = nullptr;
  if (I.envOn) {
    if (!environment) own = loadLookEnvironment(look);
    equirect = environment ? &environment->equirect : &own.equirect;
    I.env = std::make_unique<EnvironmentLight>(*equirect, look.f(P::env_rotation), std::exp2(double(look.f(P::env_intensity))));
  }

  // Media of the scattering tissues (the baker's, render/offline/media.h), one profile each.
  const double scatterScale = look.f(P::bake_scattering);
  auto profileFor = [&](ShadingModel model) -> int {
    const Medium med = mediumFor(model, look);
    if (!med.scatters || scatterScale <= 0.0) return -1;
    I.profiles.push_back(DiffusionProfile3::fromMedium(med, scatterScale));
    return int(I.profiles.size()) - 1;
  };
  std::map<ShadingModel, int> profileOf;
  for (ShadingModel mdl : {ShadingModel::Skin, ShadingModel::Teeth, ShadingModel::Gums, ShadingModel::Tongue,
                           ShadingModel::Sclera})
    profileOf[mdl] = profileFor(mdl);
  I.scleraProfile = profileOf[ShadingModel::Sclera];

  I.parts.resize(scene.parts.size());
  for (size_t i = 0; i < scene.parts.size(); ++i) {
    const ScenePart& sp = scene.parts[i];
    PartMaterial& pm = I.parts[i];
    Material& m = pm.base;
    m.part = int(i);
    m.materialId = shadingModelInfo(sp.model).materialId;
    const ShadingModelInfo& info = shadingModelInfo(sp.model);
    const MaterialConstants c = materialConstants(look, info.group);
    m.albedo = dvec3(bakeAlbedoForPath(sp.model, look));
    m.specAlbedo = c.specularAlbedo;
    m.k1 = c.specularExponent;
    m.k2 = c.specularExponent2;
    m.mix = c.specularMix;
    m.ior = c.ior;
    if (sp.model == ShadingModel::Teeth) {
      m.specAlbedo = look.f(P::teeth_specular_albedo);
      m.k1 = m.k2 = look.f(P::teeth_specular_exponent);
      m.ior = look.f(P::teeth_ior);
    } else if (sp.model == ShadingModel::Gums) {
      m.specAlbedo = look.f(P::gums_specular_albedo);
      m.k1 = m.k2 = look.f(P::gums_specular_exponent);
      m.ior = look.f(P::gums_ior);
    } else if (sp.model == ShadingModel::TearFilm) {
      m.kind = Material::Kind::ThinCoat;
      m.ior = look.f(P::tear_film_ior);
    } else if (sp.model == ShadingModel::Cornea) {  // a clear part outside any eye: a dielectric mesh
      m.kind = Material::Kind::Dielectric;
      m.ior = look.f(P::cornea_ior);
    }
    pm.skinRegions = sp.model == ShadingModel::Skin && c.regionStrength > 0.0f;
    if ((sp.model == ShadingModel::Teeth || sp.model == ShadingModel::Gums || sp.model == ShadingModel::Tongue) &&
        sp.dentition >= 0 && size_t(sp.dentition) < scene.dentitions.size()) {
      pm.mouth = sp.model == ShadingModel::Teeth ? 1 : 2;
      pm.dentition = scene.dentitions[size_t(sp.dentition)];
      pm.worldToObject = glm::inverse(sp.transform);
      pm.mesh = sp.mesh;
    } else if (sp.model == ShadingModel::Tongue) {
      pm.mouth = 2;  // no dentition: the mottling only
      pm.worldToObject = glm::inverse(sp.transform);
    }
    if (settings.brdf == PathSettings::Brdf::Physical) {
      auto it = profileOf.find(sp.model);
      if (it != profileOf.end() && it->second >= 0) {
        m.scatters = true;
        m.profile = it->second;
      }
    }
    // An albedo map (sRGB) multiplies the constant, as the shaders do.
    if (auto t = sp.textures.find("albedo"); t != sp.textures.end() && t->second.present()) {
      std::string warning;
      Image img = loadTextureOrChecker(t->second, warning);
      for (float& v : img.pixels) v = float(shading::srgbDecode(v));
      pm.albedoMap = std::move(img);
      if (c.albedoFromModel) m.albedo = dvec3(1.0);  // the map replaces the colour model
    }
  }

  if (!scene.eyes.empty()) {
    const int size = std::min(look.i(P::eye_texture_size), 1024);
    I.irisTex = cachedIrisTexture(IrisTextureParams{IrisColor(look.i(P::iris_color)), uint32_t(look.i(P::iris_seed)), size});
    I.scleraTex = cachedScleraTexture(ScleraTextureParams{uint32_t(look.i(P::sclera_seed)), look.f(P::sclera_vascularity), size});
    I.irisTint = dvec3(look.v3(P::iris_tint));
    I.scleraTint = dvec3(look.v3(P::sclera_tint));
    I.limbalRing = look.f(P::iris_limbal_ring);
    I.pupilMm = settings.pupilDiameterMm > 0.0
                    ? settings.pupilDiameterMm
                    : pupilTargetMm(look, adaptingRadianceCpu(scene, look, equirect));
  }

  const size_t n = size_t(width) * height;
  I.sum.assign(n * 4, 0.0);
  I.normal.assign(n * 3, 0.0f);
  I.depth.assign(n, 0.0f);
  I.material.assign(n, 0.0f);
  I.covered.assign(n, 0);
}

}  // namespace eyetooth
