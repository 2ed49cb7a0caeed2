#include "gyropanel/views/projection_3d.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "gyropanel/model/units.hpp"

namespace gyropanel::views {

void OrbitCamera::orbit(float dx_px, float dy_px) {
  // Dragging right turns the scene right, like grabbing it: the camera looks further left.
  yaw_deg = std::remainder(yaw_deg - 0.4 * dx_px, 360.0);
  pitch_deg = std::clamp(pitch_deg + 0.4 * dy_px, 0.0, 89.0);
}

void OrbitCamera::zoom_by(float wheel_notches) {
  zoom = std::clamp(zoom * std::pow(1.15, double(wheel_notches)), 0.25, 50.0);
}

double auto_vertical_scale(const Extents& e) {
  const double horizontal = std::max(e.x_max_m - e.x_min_m, e.y_max_m - e.y_min_m);
  const double vertical = e.z_max_m - std::min(0.0, e.z_min_m);
  if (!(vertical > 0.0) || !(horizontal > 0.0)) return 1.0;
  return std::clamp(horizontal / 3.0 / vertical, 1.0, 50.0);
}

Projection3D::Projection3D(const OrbitCamera& camera, const Extents& e, double vertical_scale, ImVec2 min, ImVec2 max)
    : vertical_scale_(vertical_scale > 0.0 ? vertical_scale : 1.0) {
  // The box of the flight in scene units, the ground included.
  const Eigen::Vector3d lo(e.y_min_m, e.x_min_m, std::min(0.0, e.z_min_m) * vertical_scale_);
  const Eigen::Vector3d hi(e.y_max_m, e.x_max_m, std::max(0.0, e.z_max_m) * vertical_scale_);
  target_ = 0.5 * (lo + hi);
  radius_ = std::max(0.5 * (hi - lo).norm(), 1.0);

  const double yaw = units::deg_to_rad(camera.yaw_deg);
  const double pitch = units::deg_to_rad(std::clamp(camera.pitch_deg, 0.0, 89.0));
  const double half_fov = units::deg_to_rad(std::clamp(camera.fov_deg, 5.0, 120.0)) * 0.5;
  const Eigen::Vector3d forward(std::sin(yaw) * std::cos(pitch), std::cos(yaw) * std::cos(pitch), -std::sin(pitch));
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  rotation_.row(0) = right.transpose();
  rotation_.row(1) = up.transpose();
  rotation_.row(2) = forward.transpose();

  const double zoom = std::max(camera.zoom, 1e-3);
  const double distance = radius_ / std::sin(half_fov) / zoom;
  eye_ = target_ - forward * distance;
  near_ = radius_ * 1e-3;

  centre_ = ImVec2(0.5f * (min.x + max.x), 0.5f * (min.y + max.y));
  // The fov spans the viewport's smaller side, so the sphere fits both ways.
  const double side = std::max(1.0f, std::min(max.x - min.x, max.y - min.y));
  focal_px_ = 0.5 * side / std::tan(half_fov);
}

Eigen::Vector3d Projection3D::to_camera(const Eigen::Vector3d& scene) const { return rotation_ * (scene - eye_); }

ImVec2 Projection3D::screen(const Eigen::Vector3d& c) const {
  const double sx = focal_px_ * c.x() / c.z(), sy = focal_px_ * c.y() / c.z();
  // Far off-screen points stay finite floats; the clip rectangle does the rest.
  return ImVec2(float(centre_.x + std::clamp(sx, -1e5, 1e5)), float(centre_.y - std::clamp(sy, -1e5, 1e5)));
}

std::optional<ImVec2> Projection3D::project(const Eigen::Vector3d& scene) const {
  const Eigen::Vector3d c = to_camera(scene);
  if (!(c.z() >= near_)) return std::nullopt;
  return screen(c);
}

bool Projection3D::project_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, ImVec2& pa, ImVec2& pb) const {
  Eigen::Vector3d ca = to_camera(a), cb = to_camera(b);
  const bool ina = ca.z() >= near_, inb = cb.z() >= near_;
  if (!ina && !inb) return false;
  // Cut the segment where it crosses the near plane.
  if (!ina) ca = ca + (cb - ca) * ((near_ - ca.z()) / (cb.z() - ca.z()));
  if (!inb) cb = cb + (ca - cb) * ((near_ - cb.z()) / (ca.z() - cb.z()));
  pa = screen(ca);
  pb = screen(cb);
  return true;
}

}  // namespace gyropanel::views
