// Which materials receive screen-space AO (spec 1.2.3, 1.4): receivesAo(material) and
// the mask view's maskColor(material) are generated from the shading-model registry
// (render/core/shading_models.cpp) and prepended to every shader.

// shading.debug_view values that show data (normals, hit points, the AO term, the mask),
// not radiance: no AO is applied to them and no exposure or tone map either.
bool debugViewIsData() {
  int v = shading.debug_view;
  return v == SHADING_DEBUG_VIEW_NORMALS || v == SHADING_DEBUG_VIEW_IRIS_HIT || v == SHADING_DEBUG_VIEW_AO ||
         v == SHADING_DEBUG_VIEW_MASK || v == SHADING_DEBUG_VIEW_SHADOWS;
}
