#pragma once
// The 3D view's camera: an orbit around the centre of the flight's extents
// (Eqs 19-21), perspective, with the altitude optionally exaggerated. World points are the
// flight's (x north, y east, z up) in metres; the scene is right-handed (east, north, up).
// The Eigen-based projection is in projection_3d.hpp, included only by the 3D panel's code.
#include "gyropanel/model/trajectory.hpp"

namespace gyropanel::views {

struct OrbitCamera {
  double yaw_deg = 30.0;    // compass direction the camera looks towards (0: looking north)
  double pitch_deg = 30.0;  // how far it looks down, 0 (level) ... 89
  double zoom = 1.0;        // 1: the whole flight fits; 2: twice as close
  double fov_deg = 40.0;    // vertical field of view

  // Mouse: a drag of (dx, dy) pixels turns by 0.4 deg a pixel; wheel notches zoom by 1.15x.
  void orbit(float dx_px, float dy_px);
  void zoom_by(float wheel_notches);
};

// Vertical exaggeration that makes the altitude span at least a third of the horizontal
// span (flights climb a few km over tens of km), 1 when it already is, at most 50.
double auto_vertical_scale(const Extents& e);

}  // namespace gyropanel::views
