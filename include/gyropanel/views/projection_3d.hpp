#pragma once
// The 3D view's projection (Eigen): perspective from an OrbitCamera onto the viewport. Only the
// 3D panel's code includes this, so Eigen reaches no other file.
#include <optional>

#include <imgui.h>
#include <Eigen/Core>

#include "gyropanel/views/camera.hpp"
#include "gyropanel/views/path_view.hpp"

namespace gyropanel::views {

// World (x north, y east, z up) to scene (east, north, up x vertical_scale).
inline Eigen::Vector3d to_scene(const Vec3& p, double vertical_scale) { return {p.y, p.x, p.z * vertical_scale}; }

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

// The 3D panel's projection in rectangle r, fitted to the flight and its ground grid.
Projection3D path_projection(const PathViewInput& in, const PathViewState& state, const Rect& r);

}  // namespace gyropanel::views
