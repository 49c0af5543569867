// Which materials receive screen-space AO in the composite (spec 1.2.3, 1.4):
// the eyeballs, teeth and gums (the mouth region); never skin, the background or the
// generic reference-sphere material, whose pixels must stay exactly D + S.
bool receivesAo(int material) {
  return material == ET_MATERIAL_EYE || material == ET_MATERIAL_TEETH || material == ET_MATERIAL_GUMS;
}

// shading.debug_view values that show data (normals, hit points, the AO term, the mask),
// not radiance: no AO is applied to them and no exposure or tone map either.
bool debugViewIsData() {
  int v = shading.debug_view;
  return v == SHADING_DEBUG_VIEW_NORMALS || v == SHADING_DEBUG_VIEW_IRIS_HIT || v == SHADING_DEBUG_VIEW_AO ||
         v == SHADING_DEBUG_VIEW_MASK;
}
