#include "gyropanel/model/angles.hpp"

#include <cmath>

namespace gyropanel {

double wrap_360(double deg) {
  double r = std::fmod(deg, 360.0);  // exact, in (-360, 360)
  if (r < 0.0) r += 360.0;           // may round up to exactly 360 for tiny negatives
  if (r >= 360.0) r = 0.0;
  return r + 0.0;  // turns -0 into +0
}

double wrap_180(double deg) {
  double r = std::fmod(deg + 180.0, 360.0);
  if (r < 0.0) r += 360.0;
  return r - 180.0;
}

}  // namespace gyropanel
