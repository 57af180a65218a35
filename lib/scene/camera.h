// Camera and light of a 3D scene (6.1.1): perspective or orthographic, explicit or framed
// automatically around the model; a directional light with ambient.
#pragma once
#include <algorithm>
#include <string>

#include "core/projection.h"
#include "scene/fields.h"
#include "scene/mesh.h"

namespace plb {

struct CameraSpec {
  bool perspective = true;
  bool automatic = true;          // frame the whole model from azimuth and elevation
  // degrees; azimuth 0 looks along -z, 90 along -x
  double azimuth = field(Field::CameraAzimuth).def, elevation = field(Field::CameraElevation).def;
  double fov = field(Field::CameraFov).def;        // vertical field of view (degrees), perspective
  double margin = field(Field::CameraMargin).def;  // fraction of the paper left free on each side
  Vec3 eye{0, 0, 5}, target{0, 0, 0}, up{0, 1, 0};  // explicit camera
  double ortho_height = field(Field::CameraHeight).def;  // explicit orthographic (0 = auto)
};

struct LightSpec {
  bool relative_to_camera = true;  // azimuth/elevation in the camera's frame (else world)
  double azimuth = field(Field::LightAzimuth).def, elevation = field(Field::LightElevation).def;
  bool explicit_direction = false;
  Vec3 direction{0, 1, 0};  // towards the light, when explicit
  double ambient = field(Field::LightAmbient).def, diffuse = field(Field::LightDiffuse).def;
  double specular = field(Field::LightSpecular).def, shininess = field(Field::LightShininess).def;
  double reflected = field(Field::LightReflected).def;  // kr, smooth regions only (docs/scenes.md)
  bool shadows = true;
};

// Returns the aspect (width / height) the automatic camera would like for the model, in
// [0.5, 2]: the shape of its projection.
double preferred_aspect(const CameraSpec& cam, const Mesh& mesh);
// Resolves the camera for a paper of width x height cells. Throws PLB_ERROR_OUT_OF_RANGE for a
// degenerate explicit camera (eye on the target, up along the view).
View make_view(const CameraSpec& cam, const Mesh& mesh, int width, int height);
// An orthographic view along -light covering the model: the shadow map's view.
View light_view(Vec3 to_light, const Mesh& mesh, int side);
// The unit vector towards the light in world coordinates.
Vec3 light_direction(const LightSpec& light, const View& view);

}  // namespace plb
