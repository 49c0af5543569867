#include "render/gl/pass_shadow.h"

#include <algorithm>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/core/params.h"
#include "render/core/scene_parts.h"
#include "render/gl/environment_gpu.h"
#include "render/gl/scene.h"
#include "render/gl/shader_program.h"

namespace eyetooth {

ShadowMaps::ShadowMaps() {
  glCreateSamplers(1, &compareSampler_);
  glCreateSamplers(1, &depthSampler_);
  for (GLuint s : {compareSampler_, depthSampler_}) {
    glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  // Hardware 2x2 bilinear percentage-closer compare: lit where receiver <= stored depth.
  glSamplerParameteri(compareSampler_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glSamplerParameteri(compareSampler_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glSamplerParameteri(compareSampler_, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glSamplerParameteri(compareSampler_, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glSamplerParameteri(depthSampler_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glSamplerParameteri(depthSampler_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glCreateFramebuffers(1, &fbo_);
  ensure(1, 1, 1);
}

ShadowMaps::~ShadowMaps() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &lights_);
  glDeleteTextures(1, &env_);
  glDeleteSamplers(1, &compareSampler_);
  glDeleteSamplers(1, &depthSampler_);
}

bool ShadowMaps::ensure(int lights, int env, int layers) {
  bool allocated = false;
  if (lights != lightRes_ || layers != lightLayers_) {
    allocated = true;
    glDeleteTextures(1, &lights_);
    glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &lights_);
    glTextureStorage3D(lights_, 1, GL_DEPTH_COMPONENT32F, lights, lights, layers);
    lightRes_ = lights;
    lightLayers_ = layers;
    contents.clear();
  }
  if (env != envRes_) {
    allocated = true;
    glDeleteTextures(1, &env_);
    glCreateTextures(GL_TEXTURE_2D, 1, &env_);
    glTextureStorage2D(env_, 1, GL_DEPTH_COMPONENT32F, env, env);
    envRes_ = env;
    contents.clear();
  }
  return allocated;
}

void ShadowMaps::bind(ShaderProgram& prog) const {
  glBindTextureUnit(ET_TEX_SHADOW, lights_);
  glBindTextureUnit(ET_TEX_SHADOW_DEPTH, lights_);
  glBindTextureUnit(ET_TEX_SHADOW_ENV, env_);
  glBindTextureUnit(ET_TEX_SHADOW_ENV_DEPTH, env_);
  glBindSampler(ET_TEX_SHADOW, compareSampler_);
  glBindSampler(ET_TEX_SHADOW_DEPTH, depthSampler_);
  glBindSampler(ET_TEX_SHADOW_ENV, compareSampler_);
  glBindSampler(ET_TEX_SHADOW_ENV_DEPTH, depthSampler_);
  glm::mat4 view[ET_SHADOW_MAPS];
  glm::vec4 frame[ET_SHADOW_MAPS], source[ET_SHADOW_MAPS];
  for (int i = 0; i < ET_SHADOW_MAPS; ++i) {
    const auto& v = views[size_t(i)];
    view[i] = v ? v->view : glm::mat4(1.0f);
    frame[i] = v ? glm::vec4(1.0f, v->perspective ? 1.0f : 0.0f, v->nearPlane, v->farPlane) : glm::vec4(0, 0, 0, 1);
    source[i] = v ? glm::vec4(v->scale, v->sourceSize, float(i == ET_SHADOW_ENV ? envRes_ : lightRes_), 0.0f)
                  : glm::vec4(1, 0, 1, 0);
  }
  glUniformMatrix4fv(prog.uniform("u_shadowView"), ET_SHADOW_MAPS, GL_FALSE, glm::value_ptr(view[0]));
  glUniform4fv(prog.uniform("u_shadowFrame"), ET_SHADOW_MAPS, glm::value_ptr(frame[0]));
  glUniform4fv(prog.uniform("u_shadowSource"), ET_SHADOW_MAPS, glm::value_ptr(source[0]));
  glUniform3fv(prog.uniform("u_envDominant"), 1, glm::value_ptr(envDominant));
}

int ShadowMaps::activeMask() const {
  int mask = 0;
  for (int i = 0; i < ET_SHADOW_MAPS; ++i)
    if (views[size_t(i)]) mask |= 1 << i;
  return mask;
}

void bindNoShadows(ShaderProgram& prog) {
  glm::vec4 frame[ET_SHADOW_MAPS];
  for (glm::vec4& f : frame) f = glm::vec4(0, 0, 0, 1);  // x = 0: map off, as bind() writes it
  glUniform4fv(prog.uniform("u_shadowFrame"), ET_SHADOW_MAPS, glm::value_ptr(frame[0]));
}

std::vector<std::string> shadowProgramDefines(const ShadowMaps* maps, const Look& look) {
  std::vector<std::string> d = {"ET_SHADOW_MAPS_ON " + std::to_string(maps ? maps->activeMask() : 0)};
  if (look.i(P::shadow_quality) == 1) d.push_back("ET_SHADOW_FAST");
  return d;
}

namespace {

// What a map draws, in order: the opaque casters with `plain`, then the lash cards (alpha-tested
// strands) with `lashes` when their shadow is on.
struct Caster {
  ShaderProgram* prog;
  const SceneObject* object;
};
std::vector<Caster> casters(ShaderProgram& plain, ShaderProgram& lashes, const Scene& scene, const Look& look) {
  std::vector<Caster> c;
  for (ShaderProgram* prog : {&plain, &lashes}) {
    const bool lashPass = prog == &lashes;
    if (lashPass && !(look.f(P::shadow_eyelash_opacity) > 0.0f)) continue;
    for (const SceneObject& o : scene.objects)
      if (o.castsShadow && (o.material == ET_MATERIAL_EYELASHES) == lashPass) c.push_back({prog, &o});
  }
  return c;
}

// Caster c's program and uniforms for view v; the program's own (the view, the look) only when
// it is not `bound` already, which it becomes.
void bindCaster(const Caster& c, ShaderProgram& lashes, const Look& look, const ShadowView& v,
                const ShaderProgram*& bound) {
  ShaderProgram& prog = *c.prog;
  const bool lashPass = &prog == &lashes;
  if (&prog != bound) {
    bound = &prog;
    glUseProgram(prog.id());
    if (lashPass) prog.uploadLook(look);
    glUniformMatrix4fv(prog.uniform("u_lightViewProj"), 1, GL_FALSE, glm::value_ptr(v.viewProj));
    glUniformMatrix4fv(prog.uniform("u_lightView"), 1, GL_FALSE, glm::value_ptr(v.view));
    glUniform2f(prog.uniform("u_depthRange"), v.nearPlane, v.farPlane);
  }
  glUniformMatrix4fv(prog.uniform("u_model"), 1, GL_FALSE, glm::value_ptr(c.object->model));
  if (lashPass) {
    int albedoMap = 0;
    for (const TextureBinding& b : c.object->textures)
      if (b.unit == ET_TEX_ALBEDO) glBindTextureUnit(GLuint(b.unit), b.texture), albedoMap = 1;
    glUniform1i(prog.uniform("u_colorMapMask"), albedoMap);
  }
}

template <typename T>
void append(std::string& s, const T& v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// Everything the maps' texels depend on, as bytes: equal strings, equal maps.
std::string shadowContents(const ShadowMaps& maps, const Scene& scene, const Look& look, const ShaderProgram& plain,
                           ShaderProgram& lashes) {
  std::string s;
  append(s, maps.lightResolution());
  append(s, maps.envResolution());
  append(s, plain.id());
  append(s, lashes.id());
  // The look values the lash strands read (eyelashes.*, shadow.eyelash_opacity); no curves among them.
  // Only those: the program's uniform structs make every shadow.* member active too, and
  // shadow.quality (the interaction frame's fast filter) or the receivers' bias do not change
  // what the maps hold (with them every drag's first frame and every return to rest redrew them).
  lashes.uploadLook(look);
  for (size_t i = 0; i < paramTable().size(); ++i)
    if (lashes.usesLookParam(i) && (paramTable()[i].group == "eyelashes" || P(i) == P::shadow_eyelash_opacity))
      append(s, look[P(i)].v), append(s, look[P(i)].i);
  for (const auto& v : maps.views) {
    append(s, v.has_value());
    if (v) append(s, v->viewProj), append(s, v->view), append(s, v->nearPlane), append(s, v->farPlane);
  }
  for (const SceneObject& o : scene.objects) {
    if (!o.castsShadow) continue;
    append(s, o.mesh->generation());
    append(s, o.model);
    append(s, o.material);
    for (const TextureBinding& b : o.textures) append(s, b.unit), append(s, b.texture);
  }
  return s;
}

}  // namespace

bool runShadowPass(ShaderLibrary& shaders, const Scene& scene, const Look& look, const EnvironmentGpu* env,
                   ShadowMaps& maps, size_t trianglesPerCall, bool allocateApart) {
  for (auto& v : maps.views) v.reset();
  if (!look.b(P::shadow_enabled) || !scene.parts) {
    maps.drawing = false;
    return true;
  }
  // The frusta enclose every drawn part (computed once per scene build).
  const glm::vec3 lo = scene.parts->extentMin, hi = scene.parts->extentMax;
  if (!(hi.x > lo.x || hi.y > lo.y || hi.z > lo.z)) {
    maps.drawing = false;
    return true;
  }
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float radius = 0.5f * glm::length(hi - lo);

  for (int i = 0; i < ET_MAX_LIGHTS; ++i) {
    const LightParams& L = kLightParams[i];
    if (!look.b(L.enabled) || !look.b(L.shadow) || !(look.f(L.intensity) > 0.0f)) continue;
    maps.views[size_t(i)] = look.i(L.type) == 1
                                ? pointShadowView(look.v3(L.position), centre, radius, look.f(L.softness))
                                : directionalShadowView(look.v3(L.position), centre, radius, look.f(L.softness));
  }
  // Layers up to the last shadowed light's: one for the default look instead of ET_MAX_LIGHTS
  // (at 2048^2, 16 MB each that the driver zero-fills and the process page-faults in).
  int layers = 1;
  for (int i = 0; i < ET_MAX_LIGHTS; ++i)
    if (maps.views[size_t(i)]) layers = i + 1;
  const int res = look.i(P::shadow_resolution);
  if (maps.ensure(res, std::max(256, res / 4), layers) && allocateApart) return false;  // drawn in the next call
  if (env && look.b(P::env_enabled) && look.f(P::shadow_environment) > 0.0f) {
    maps.envDominant = env->dominantDirection(look);
    maps.views[ET_SHADOW_ENV] =
        directionalShadowView(maps.envDominant, centre, radius, look.f(P::shadow_environment_softness));
  }

  ShaderProgram& plain = shaders.get({"shadow_caster.vert", "shadow_caster.frag", {}});
  ShaderProgram& lashes = shaders.get({"shadow_caster.vert", "shadow_caster.frag", {"ET_SHADOW_LASHES"}});
  // Directional maps: the projection's depth is the linear depth (shadow_caster.frag ET_SHADOW_ORTHO).
  ShaderProgram& plainOrtho = shaders.get({"shadow_caster.vert", "shadow_caster.frag", {"ET_SHADOW_ORTHO"}});
  ShaderProgram& lashesOrtho =
      shaders.get({"shadow_caster.vert", "shadow_caster.frag", {"ET_SHADOW_LASHES", "ET_SHADOW_ORTHO"}});
  std::string contents = shadowContents(maps, scene, look, plain, lashes);
  append(contents, plainOrtho.id());
  append(contents, lashesOrtho.id());
  if (maps.drawing ? contents != maps.pendingContents : contents != maps.contents) {
    // A redraw (again, when what the maps show changed during one in steps).
    maps.contents.clear();  // until every map is drawn (a throw below leaves them invalid)
    maps.pendingContents = std::move(contents);
    maps.drawing = true;
    maps.cursorMap = 0;
    maps.cursorCaster = maps.cursorTriangle = 0;
  } else if (!maps.drawing) {
    return true;  // the maps already show this
  }
  size_t budget = trianglesPerCall > 0 ? trianglesPerCall : std::numeric_limits<size_t>::max();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);  // open meshes (a head's shell, lids) cast from both sides
  glDisable(GL_BLEND);
  glNamedFramebufferDrawBuffer(maps.framebuffer(), GL_NONE);
  glNamedFramebufferReadBuffer(maps.framebuffer(), GL_NONE);
  auto pause = [] {
    glDisable(GL_DEPTH_CLAMP);
    glDisable(GL_DEPTH_TEST);
    return false;
  };
  for (; maps.cursorMap < ET_SHADOW_MAPS; ++maps.cursorMap, maps.cursorCaster = maps.cursorTriangle = 0) {
    const auto& v = maps.views[size_t(maps.cursorMap)];
    if (!v) continue;
    const bool isEnv = maps.cursorMap == ET_SHADOW_ENV;
    if (isEnv) glNamedFramebufferTexture(maps.framebuffer(), GL_DEPTH_ATTACHMENT, maps.envTexture(), 0);
    else glNamedFramebufferTextureLayer(maps.framebuffer(), GL_DEPTH_ATTACHMENT, maps.lightTexture(), 0, maps.cursorMap);
    if (glCheckNamedFramebufferStatus(maps.framebuffer(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      pause();  // no depth test or clamp left on for the passes after
      throw std::runtime_error("shadow map framebuffer incomplete");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, maps.framebuffer());
    const int size = isEnv ? maps.envResolution() : maps.lightResolution();
    glViewport(0, 0, size, size);
    if (maps.cursorCaster == 0 && maps.cursorTriangle == 0) {
      const float one = 1.0f;
      glClearNamedFramebufferfv(maps.framebuffer(), GL_DEPTH, 0, &one);
    }
    // Depth clamped, not clipped, at the map's near and far: what gl_FragDepth's clamp gives.
    if (v->perspective) glDisable(GL_DEPTH_CLAMP);
    else glEnable(GL_DEPTH_CLAMP);
    ShaderProgram& lashProg = v->perspective ? lashes : lashesOrtho;
    const std::vector<Caster> list = casters(v->perspective ? plain : plainOrtho, lashProg, scene, look);
    const ShaderProgram* bound = nullptr;  // per map: its view's uniforms
    for (; maps.cursorCaster < list.size(); ++maps.cursorCaster, maps.cursorTriangle = 0) {
      if (budget == 0) return pause();
      const Caster& c = list[maps.cursorCaster];
      bindCaster(c, lashProg, look, *v, bound);
      const size_t n = c.object->mesh->triangleCount();
      const size_t take = std::min(n - std::min(maps.cursorTriangle, n), budget);
      c.object->mesh->drawTriangles(maps.cursorTriangle, take);
      maps.cursorTriangle += take;
      budget -= take;
      if (maps.cursorTriangle < n) return pause();
    }
  }
  glDisable(GL_DEPTH_CLAMP);
  glDisable(GL_DEPTH_TEST);
  maps.contents = std::move(maps.pendingContents);
  maps.pendingContents.clear();
  maps.drawing = false;
  ++maps.redraws;
  return true;
}

}  // namespace eyetooth
