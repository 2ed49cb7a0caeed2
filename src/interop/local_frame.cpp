#include "gyropanel/interop/local_frame.hpp"

#include <GeographicLib/AzimuthalEquidistant.hpp>
#include <GeographicLib/Geodesic.hpp>

namespace gyropanel::interop {

struct LocalFrame::Impl {
  GeographicLib::AzimuthalEquidistant projection{GeographicLib::Geodesic::WGS84()};
};

LocalFrame::LocalFrame(double origin_lat_deg, double origin_lon_deg)
    : impl_(std::make_unique<Impl>()), lat0_(origin_lat_deg), lon0_(origin_lon_deg) {}
LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(const LocalFrame& other)
    : impl_(std::make_unique<Impl>()), lat0_(other.lat0_), lon0_(other.lon0_) {}
LocalFrame& LocalFrame::operator=(const LocalFrame& other) {
  lat0_ = other.lat0_;
  lon0_ = other.lon0_;
  return *this;
}

// GeographicLib's projection has x east and y north; ours has x north and y east.
GeoPoint LocalFrame::to_geo(double x_north_m, double y_east_m) const {
  GeoPoint p;
  double azimuth = 0.0, reciprocal_scale = 0.0;
  impl_->projection.Reverse(lat0_, lon0_, y_east_m, x_north_m, p.lat_deg, p.lon_deg, azimuth, reciprocal_scale);
  return p;
}

LocalPoint LocalFrame::to_local(double lat_deg, double lon_deg) const {
  LocalPoint p;
  double azimuth = 0.0, reciprocal_scale = 0.0;
  impl_->projection.Forward(lat0_, lon0_, lat_deg, lon_deg, p.y_east_m, p.x_north_m, azimuth, reciprocal_scale);
  return p;
}

}  // namespace gyropanel::interop
