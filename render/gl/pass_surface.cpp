#include "render/gl/pass_surface.h"

#include <algorithm>
#include <chrono>
#include <glm/gtc/type_ptr.hpp>
#include <vector>

#include "render/core/camera.h"
#include "render/core/material_constants.h"
#include "render/core/skin_color.h"
#include "render/gl/environment_gpu.h"
#include "render/gl/pass_shadow.h"
#include "render/gl/pass_shadow_mask.h"
#include "render/gl/pass_timer.h"
#include "render/gl/frame_targets.h"
#include "render/core/params.h"
#include "render/gl/scene.h"
#include "render/gl/shader_program.h"
#include "shaders/common_constants.h"

namespace eyetooth {

namespace {

// The part's material constants from its shading model's look group (render/core/material_constants.h):
// surface.frag and skin.frag read the uniforms they declare; the others are ignored (location -1).
void setMaterialConstants(ShaderProgram& prog, const Look& look, const std::string& group) {
  if (group.empty()) return;
  const MaterialConstants c = materialConstants(look, group);
  glUniform3fv(prog.uniform("u_albedo"), 1, glm::value_ptr(c.albedo));
  glUniform1i(prog.uniform("u_albedoFromModel"), c.albedoFromModel ? 1 : 0);
  glUniform1f(prog.uniform("u_specularAlbedo"), c.specularAlbedo);
  glUniform1f(prog.uniform("u_specularExponent"), c.specularExponent);
  glUniform1f(prog.uniform("u_specularExponent2"), c.specularExponent2);
  glUniform1f(prog.uniform("u_specularMix"), c.specularMix);
  glUniform1f(prog.uniform("u_ior"), c.ior);
  glUniform1i(prog.uniform("u_normalSpace"), c.normalSpace);
  const int regions = c.regionTints.size() == skinRegions().size() ? int(c.regionTints.size()) : 0;
  glUniform1f(prog.uniform("u_regionStrength"), regions ? c.regionStrength : 0.0f);
  if (regions) {
    // skin.frag's slots (skinRegionSlots(): a mirrored pair is one, its radius.x negative).
    static const std::vector<SkinRegionSlot> slots = skinRegionSlots();
    std::vector<glm::vec4> ellipses, tints;  // tints: rgb, a: where the falloff starts
    for (const SkinRegionSlot& sl : slots) {
      const SkinRegion& r = skinRegions()[size_t(sl.region)];
      ellipses.push_back({r.centre, sl.mirrored ? -r.radius.x : r.radius.x, r.radius.y});
      tints.push_back({c.regionTints[size_t(sl.region)], r.inner});
    }
    glUniform4fv(prog.uniform("u_regionEllipse"), GLsizei(slots.size()), glm::value_ptr(ellipses[0]));
    glUniform4fv(prog.uniform("u_regionTint"), GLsizei(slots.size()), glm::value_ptr(tints[0]));
  }
}

// The eye-occlusion shell's rim (render/core/part_geometry.h) for eye_occlusion.frag.
void setRimUniforms(ShaderProgram& prog, const OcclusionRim& rim) {
  glUniform4fv(prog.uniform("u_rimPoints"), GLsizei(rim.points.size()), glm::value_ptr(rim.points[0]));
  glUniform1i(prog.uniform("u_rimPointCount"), GLint(rim.points.size()));
  glUniform4fv(prog.uniform("u_rimLoops"), GLsizei(rim.loops.size()), glm::value_ptr(rim.loops[0]));
  glUniform4fv(prog.uniform("u_rimLoopExtent"), GLsizei(rim.loopExtent.size()), glm::value_ptr(rim.loopExtent[0]));
}

}  // namespace

bool runSurfacePass(ShaderLibrary& shaders, const Scene& scene, const Camera& camera, const Look& look,
                    FrameTargets& t, SurfaceShading shading, PassTimer* timer, SurfaceCursor* cursor, double msPerCall) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const bool baseline = shading == SurfaceShading::Baseline;
  // A cursor into another list of parts (the scene rebuilt between calls) starts the band over.
  const size_t first = cursor && cursor->objects == scene.objects.size() ? std::min(cursor->object, scene.objects.size()) : 0;
  t.surfaceFbo.bind(t.width, t.height);
  const glm::vec3 bg = look.v3(P::background_color);
  const float clearColor[4] = {bg.r, bg.g, bg.b, 0.0f};  // alpha 0: background
  const float clearDepth = 1.0f;
  const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  if (first == 0) {
    glClearNamedFramebufferfv(t.surfaceFbo.id(), GL_COLOR, 0, clearColor);
    for (int i = 1; i <= 3; ++i) glClearNamedFramebufferfv(t.surfaceFbo.id(), GL_COLOR, i, zero);
    glClearNamedFramebufferfi(t.surfaceFbo.id(), GL_DEPTH_STENCIL, 0, clearDepth, 0);
  }
  glEnable(GL_DEPTH_TEST);
  // Stencil 1 where an eyeball part (sclera, iris, cornea) is the nearest surface, so overlays
  // such as the eye-occlusion shell darken the eye and never the lids or corners' skin below them.
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glDisable(GL_BLEND);

  const float anisotropy = float(look.i(P::shading_texture_anisotropy));
  const std::vector<std::string> shadowDefines = shadowProgramDefines(scene.shadows, look);
  // Programs whose maps they filter themselves (TextureFilter::Shader: eye.frag's polar
  // iris maps, textureAniso) take that many probes, and those maps no hardware anisotropy.
  std::vector<std::string> probeDefines = shadowDefines;
  probeDefines.push_back("ET_IRIS_ANISO_PROBES " + std::to_string(int(anisotropy)));
  // Skin with a mask (shadow.skin_resolution = half) takes its visibilities from it.
  std::vector<std::string> maskDefines = shadowDefines;
  maskDefines.push_back("ET_SHADOW_MASK");
  if (scene.shadowMask && !baseline) glBindTextureUnit(ET_TEX_SHADOW_MASK, scene.shadowMask->id());
  const glm::mat4 viewProj = camera.projection(float(t.width) / float(t.height)) * camera.view();
  ShaderProgram* current = nullptr;
  auto drawn = [&](const SceneObject& o) { return o.blend != BlendMode::None && (!baseline || o.blend == BlendMode::Opaque); };
  size_t lastDrawn = 0;  // the last object this pass draws: a call never stops just before what it skips
  for (size_t i = 0; i < scene.objects.size(); ++i)
    if (drawn(scene.objects[i])) lastDrawn = i;
  bool overlays = false;
  size_t stoppedAt = 0;  // the next object, when this call stops before the last (0: it did not)
  for (size_t index = first; index < scene.objects.size(); ++index) {
    const SceneObject& o = scene.objects[index];
    if (!drawn(o)) continue;
    if (o.blend != BlendMode::Opaque && !overlays) {
      // Overlays (scene.build sorts them last): depth-tested, no depth writes, and only the
      // radiance (and, for wet layers, the specular AOV) changes; normal and material stay.
      overlays = true;
      glDepthMask(GL_FALSE);
      glEnable(GL_BLEND);
      glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      glColorMaski(3, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    }
    if (overlays) {
      glStencilFunc(o.overEyesOnly ? GL_EQUAL : GL_ALWAYS, 1, 0xFF);
      glStencilMask(0x00);
    } else {
      glStencilFunc(GL_ALWAYS, o.eye ? 1 : 0, 0xFF);
      glStencilMask(0xFF);
    }
    if (overlays) {
      const bool add = o.blend == BlendMode::Add;
      glColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
      glColorMaski(2, add, add, add, GL_FALSE);
      if (add) glBlendFunc(GL_ONE, GL_ONE);
      else glBlendFunc(GL_ZERO, GL_SRC_COLOR);  // dst * src
    }
    const bool probes = std::any_of(o.textures.begin(), o.textures.end(), [](const TextureBinding& b) { return b.filter == TextureFilter::Shader; });
    ShaderProgram& prog = baseline ? shaders.get({"surface.vert", "surface_baseline.frag", {}})
                                   : shaders.get({"surface.vert", o.fragmentShader,
                                                  probes                                  ? probeDefines
                                                  : scene.shadowMask && readsShadowMask(o) ? maskDefines
                                                                                           : shadowDefines});
    if (&prog != current) {
      current = &prog;
      glUseProgram(prog.id());
      prog.uploadLook(look);
      glUniformMatrix4fv(prog.uniform("u_viewProj"), 1, GL_FALSE, glm::value_ptr(viewProj));
      glUniform3fv(prog.uniform("u_cameraPos"), 1, glm::value_ptr(camera.position));
      glUniform3fv(prog.uniform("u_faceFront"), 1, glm::value_ptr(scene.faceFront));
      glUniform1f(prog.uniform("u_pupilDiameter"), scene.pupilDiameterMm);
      if (scene.environment) scene.environment->bind(prog);
      if (scene.shadows) scene.shadows->bind(prog);
      else bindNoShadows(prog);
    }
    bindObjectTransform(prog, o);
    glUniform1i(prog.uniform("u_material"), o.material);
    glUniform4fv(prog.uniform("u_uvRect"), 1, glm::value_ptr(o.uvRect));
    setMaterialConstants(prog, look, o.group);
    if (o.eye) {
      glUniformMatrix4fv(prog.uniform("u_eyeToWorld"), 1, GL_FALSE, glm::value_ptr(o.eye->eyeToWorld));
      glUniformMatrix4fv(prog.uniform("u_worldToEye"), 1, GL_FALSE, glm::value_ptr(o.eye->worldToEye));
      glUniform4fv(prog.uniform("u_eyeGeometry"), 1, glm::value_ptr(o.eye->geometry));
      glUniform4fv(prog.uniform("u_eyeShape"), 1, glm::value_ptr(o.eye->shape));
    }
    if (o.dentition) {
      glUniform3fv(prog.uniform("u_cylinderPoint"), 2, glm::value_ptr(o.dentition->cylinderPoint[0]));
      glUniform3fv(prog.uniform("u_cylinderAxis"), 2, glm::value_ptr(o.dentition->cylinderAxis[0]));
      glUniform4f(prog.uniform("u_teethLayout"), o.dentition->archY.x, o.dentition->archY.y, o.dentition->archY.z,
                  o.dentition->proceduralUv ? 1.0f : o.dentition->teethUv ? 2.0f : 0.0f);
    } else {
      glUniform4f(prog.uniform("u_teethLayout"), 0.0f, 0.0f, 0.0f, -1.0f);  // no cylinders (a tongue without teeth)
    }
    if (o.rim) setRimUniforms(prog, *o.rim);
    int maps = 0;  // bit i: map ET_TEX_NORMAL_DIFFUSE_R + i bound (common_hybrid_normals.glsl; 4 albedo, 5 specular)
    for (const TextureBinding& b : o.textures) {
      glBindTextureUnit(GLuint(b.unit), b.texture);
      // Every material texture filters as the look asks (GL ignores a value it already has).
      glTextureParameterf(b.texture, GL_TEXTURE_MAX_ANISOTROPY, b.filter == TextureFilter::Look ? anisotropy : 1.0f);
      if (b.unit >= ET_TEX_NORMAL_DIFFUSE_R && b.unit <= ET_TEX_SPECULAR_ALBEDO)
        maps |= 1 << (b.unit - ET_TEX_NORMAL_DIFFUSE_R);
    }
    glUniform1i(prog.uniform("u_normalMapMask"), maps & 15);
    glUniform1i(prog.uniform("u_colorMapMask"), maps >> 4);
    if (timer) {
      const std::string& f = baseline ? std::string("surface_baseline.frag") : o.fragmentShader;
      timer->begin("surface." + f.substr(0, f.rfind('.')));
    }
    o.mesh->draw(scene.drawsPreview(o));
    if (timer) timer->begin("surface");
    if (cursor && msPerCall > 0.0 && index < lastDrawn &&
        std::chrono::duration<double, std::milli>(Clock::now() - start).count() > msPerCall) {
      stoppedAt = index + 1;
      break;
    }
  }
  glStencilMask(0xFF);
  glDisable(GL_STENCIL_TEST);
  if (overlays) {
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }
  glFrontFace(GL_CCW);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  if (cursor) {
    cursor->object = stoppedAt;
    cursor->objects = scene.objects.size();
  }
  return stoppedAt == 0;
}

}  // namespace eyetooth
