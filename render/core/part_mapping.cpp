#include "render/core/part_mapping.h"

#include <cctype>

namespace eyetooth {

namespace {

using M = ShadingModel;

// Lower case, without separators: "Std_Eye_L" -> "stdeyel".
std::string normalized(const std::string& s) {
  std::string o;
  for (char c : s)
    if (std::isalnum(static_cast<unsigned char>(c))) o += char(std::tolower(static_cast<unsigned char>(c)));
  return o;
}

// Keywords tried in order when no synonym matches (more specific words first:
// "eyelash" before "eye", "eyeocclusion" before "eye").
struct Keyword {
  const char* word;
  ShadingModel model;
};
const Keyword kKeywords[] = {
    {"lash", M::Eyelashes},      {"brow", M::Eyelashes},{"occlusion", M::EyeOcclusion}, {"eyeshell", M::EyeOcclusion},
    {"tear", M::TearFilm},       {"lacrimal", M::TearFilm},      {"moisture", M::TearFilm},
    {"saliva", M::TearFilm},     {"cornea", M::Cornea},          {"iris", M::Iris},
    {"pupil", M::Iris},          {"sclera", M::Sclera},          {"eyeball", M::Sclera},
    {"teeth", M::Teeth},         {"tooth", M::Teeth},            {"gum", M::Gums},
    {"gingiva", M::Gums},        {"tongue", M::Tongue},          {"eye", M::Sclera},
    {"skin", M::Skin},           {"face", M::Skin},              {"head", M::Skin},
    {"lip", M::Skin},            {"ear", M::Skin},               {"body", M::Skin},
};

}  // namespace

const std::vector<PartSynonym>& partSynonyms() {
  static const std::vector<PartSynonym> t = {
      // ICT-FaceKit (the shipped head; material names of ICTFaceModelMaterial.mtl)
      {"ICT-FaceKit", "M_Face", M::Skin},
      {"ICT-FaceKit", "M_BackHead", M::Skin},
      {"ICT-FaceKit", "M_ScleraLeft", M::Sclera},
      {"ICT-FaceKit", "M_ScleraRight", M::Sclera},
      {"ICT-FaceKit", "M_IrisLeft", M::Iris},
      {"ICT-FaceKit", "M_IrisRight", M::Iris},
      {"ICT-FaceKit", "M_Teeth", M::Teeth},
      {"ICT-FaceKit", "M_GumsTongue", M::Gums},
      {"ICT-FaceKit", "M_EyeLashes", M::Eyelashes},
      {"ICT-FaceKit", "M_EyeOcclusion", M::EyeOcclusion},
      {"ICT-FaceKit", "M_EyeBlend", M::EyeOcclusion},
      {"ICT-FaceKit", "M_LacrimalFluid", M::TearFilm},
      // Character Creator / iClone (Std_* materials)
      {"Character Creator", "Std_Skin_Head", M::Skin},
      {"Character Creator", "Std_Skin_Body", M::Skin},
      {"Character Creator", "Std_Skin_Arm", M::Skin},
      {"Character Creator", "Std_Skin_Leg", M::Skin},
      {"Character Creator", "Std_Nails", M::Skin},
      {"Character Creator", "Std_Eye_L", M::Sclera},
      {"Character Creator", "Std_Eye_R", M::Sclera},
      {"Character Creator", "Std_Cornea_L", M::Cornea},
      {"Character Creator", "Std_Cornea_R", M::Cornea},
      {"Character Creator", "Std_Upper_Teeth", M::Teeth},
      {"Character Creator", "Std_Lower_Teeth", M::Teeth},
      {"Character Creator", "Std_Tongue", M::Tongue},
      {"Character Creator", "Std_Tearline_L", M::TearFilm},
      {"Character Creator", "Std_Tearline_R", M::TearFilm},
      {"Character Creator", "Std_Eye_Occlusion_L", M::EyeOcclusion},
      {"Character Creator", "Std_Eye_Occlusion_R", M::EyeOcclusion},
      {"Character Creator", "Std_Eyelash", M::Eyelashes},
      // MetaHuman (LOD0 mesh/material names)
      {"MetaHuman", "head", M::Skin},
      {"MetaHuman", "teeth", M::Teeth},
      {"MetaHuman", "saliva", M::TearFilm},
      {"MetaHuman", "eyeLeft", M::Sclera},
      {"MetaHuman", "eyeRight", M::Sclera},
      {"MetaHuman", "eyeshell", M::EyeOcclusion},
      {"MetaHuman", "eyeEdge", M::TearFilm},
      {"MetaHuman", "eyelashes", M::Eyelashes},
      {"MetaHuman", "cartilage", M::Skin},
      // Daz Genesis (surface names)
      {"Daz", "Face", M::Skin},
      {"Daz", "Lips", M::Skin},
      {"Daz", "Ears", M::Skin},
      {"Daz", "Head", M::Skin},
      {"Daz", "Torso", M::Skin},
      {"Daz", "EyeSocket", M::Skin},
      {"Daz", "Sclera", M::Sclera},
      {"Daz", "Irises", M::Iris},
      {"Daz", "Pupils", M::Iris},
      {"Daz", "Cornea", M::Cornea},
      {"Daz", "EyeMoisture", M::TearFilm},
      {"Daz", "Teeth", M::Teeth},
      {"Daz", "Gums", M::Gums},
      {"Daz", "Mouth", M::Gums},
      {"Daz", "Eyelashes", M::Eyelashes},
  };
  return t;
}

PartAssignment mapPartName(const std::string& materialName, const std::string& partName) {
  for (const std::string* name : {&materialName, &partName}) {
    if (name->empty()) continue;
    const std::string n = normalized(*name);
    for (const PartSynonym& s : partSynonyms())
      if (normalized(s.name) == n) return {s.model, std::string(s.family) + " name '" + *name + "'"};
  }
  for (const std::string* name : {&materialName, &partName}) {
    if (name->empty()) continue;
    const std::string n = normalized(*name);
    for (const Keyword& k : kKeywords)
      if (n.find(k.word) != std::string::npos) return {k.model, "keyword '" + std::string(k.word) + "' in '" + *name + "'"};
  }
  return {ShadingModel::Generic, "no synonym or keyword: generic"};
}

}  // namespace eyetooth
