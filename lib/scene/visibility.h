// Visibility of a model (6.1.1): the scene's part, triangles projected and clipped at the near
// plane. The rest (depth buffer, edge samples, shadows) runs on the device: device/visibility.h.
#pragma once
#include "device/device.h"
#include "device/visibility.h"
#include "scene/mesh.h"
#include "scene/camera.h"

namespace plb {

// Projects the mesh's triangles for the view, clipping them at the near plane (a triangle
// crossing it becomes one or two).
ScreenTriangles project_triangles(const Mesh& mesh, const View& view);

}  // namespace plb
