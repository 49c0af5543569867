// Which shading model a loaded part gets: from its material or part name by a table of
// synonyms for the common head families (ICT-FaceKit, Character Creator, MetaHuman, Daz),
// then by keywords, else generic. A preset's "parts" override wins over both.
// docs/HEADS.md lists the table.
#pragma once
#include <string>
#include <vector>

#include "render/core/shading_models.h"

namespace eyetooth {

struct PartAssignment {
  ShadingModel model = ShadingModel::Generic;
  std::string source;  // where it came from: "ICT-FaceKit name 'M_Face'", "keyword 'teeth' in 'UpperJaw_teeth'", ...
};

// The mapped model of a part (material name first, then part name).
PartAssignment mapPartName(const std::string& materialName, const std::string& partName);

// One row of the synonym table, for docs and tests.
struct PartSynonym {
  const char* family;  // "ICT-FaceKit", "Character Creator", "MetaHuman", "Daz"
  const char* name;    // exact name (compared case-insensitively, ignoring '_', '-', ' ' and '.')
  ShadingModel model;
};
const std::vector<PartSynonym>& partSynonyms();

}  // namespace eyetooth
