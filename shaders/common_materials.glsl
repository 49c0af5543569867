// Which materials receive screen-space AO in the composite (spec 1.2.3, 1.4):
// the eyeballs, teeth and gums (the mouth region); never skin, the background or the
// generic reference-sphere material, whose pixels must stay exactly D + S.
bool receivesAo(int material) {
  return material == ET_MATERIAL_EYE || material == ET_MATERIAL_TEETH || material == ET_MATERIAL_GUMS;
}
