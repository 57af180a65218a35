// The shading half of the scene analysis (analysis.cpp holds the regions, edge classes and
// segments): the lit tone of every face and the shaded areas with their target tones. Internal
// to lib/scene/analysis*.
#pragma once
#include "scene/analysis.h"

namespace plb {

// The lit Phong value of every face (SceneAnalysis::face_tone); L points to the light.
void light_faces(const Mesh& mesh, const View& view, const LightSpec& light, Vec3 L, SceneAnalysis& a);
// The shaded areas: a region's lit cells and its shadowed cells, with their masks; smooth
// regions' lit areas with the lighting of every cell. Needs the regions and the visibility.
void shaded_areas(const Mesh& mesh, const View& view, const LightSpec& light, Vec3 L, SceneAnalysis& a);

}  // namespace plb
