#pragma once
// The 3D view's projection: an orbit camera around the centre of the flight's extents
// (Eqs 19-21), perspective, with the altitude optionally exaggerated. World points are the
// flight's (x north, y east, z up) in metres; the scene is right-handed (east, north, up).
#include <optional>

#include <Eigen/Core>
#include <imgui.h>

#include "gyropanel/kinematics.hpp"
#include "gyropanel/trajectory.hpp"

namespace gyropanel::views {

struct OrbitCamera {
  double yaw_deg = 30.0;     // compass direction the camera looks towards (0: looking north)
  double pitch_deg = 30.0;   // how far it looks down, 0 (level) ... 89
  double zoom = 1.0;         // 1: the whole flight fits; 2: twice as close
  double fov_deg = 40.0;     // vertical field of view

  // Mouse: a drag of (dx, dy) pixels turns by 0.4 deg a pixel; wheel notches zoom by 1.15x.
  void orbit(float dx_px, float dy_px);
  void zoom_by(float wheel_notches);
};

// Vertical exaggeration that makes the altitude span at least a third of the horizontal
// span (flights climb a few km over tens of km), 1 when it already is, at most 50.
double auto_vertical_scale(const Extents& e);

// World (x north, y east, z up) to scene (east, north, up x vertical_scale).
inline Eigen::Vector3d to_scene(const Vec3& p, double vertical_scale) {
  return {p.y_m, p.x_m, p.z_m * vertical_scale};
}

class Projection3D {
 public:
  // Camera aimed at the centre of the extents' box (the ground z = 0 always included), far
  // enough that the box's bounding sphere fits the viewport at zoom 1.
  Projection3D(const OrbitCamera& camera, const Extents& extents, double vertical_scale, ImVec2 min, ImVec2 max);

  // Scene point to camera space: x right, y up, z depth (> 0 in front of the camera).
  Eigen::Vector3d to_camera(const Eigen::Vector3d& scene) const;
  // Screen point, or nothing behind (or too close to) the camera.
  std::optional<ImVec2> project(const Eigen::Vector3d& scene) const;
  std::optional<ImVec2> project(const Vec3& world) const { return project(to_scene(world, vertical_scale_)); }
  // The part of a segment in front of the near plane, projected; false if none is.
  bool project_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, ImVec2& pa, ImVec2& pb) const;

  const Eigen::Vector3d& target() const { return target_; }
  const Eigen::Vector3d& eye() const { return eye_; }
  double vertical_scale() const { return vertical_scale_; }
  double radius() const { return radius_; }
  double near_plane() const { return near_; }
  ImVec2 centre() const { return centre_; }

 private:
  ImVec2 screen(const Eigen::Vector3d& cam) const;
  Eigen::Matrix3d rotation_;  // rows: right, up, forward
  Eigen::Vector3d target_, eye_;
  double vertical_scale_ = 1.0, radius_ = 1.0, focal_px_ = 1.0, near_ = 1e-3;
  ImVec2 centre_;
};

}  // namespace gyropanel::views
