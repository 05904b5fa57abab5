#include "planner/modules/place_occupancy.h"

#include <algorithm>
#include <limits>

namespace attache::manipulation {

std::vector<bool> free_places(const Scene& scene, const DomainEncoding& enc,
                              double safety_distance) {
  std::vector<bool> out(enc.places().size(), true);
  const double inflate = safety_distance;
  for (const MovableObject& m : scene.movables) {
    double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, lo_z = lo_x;
    double hi_x = -lo_x, hi_y = -lo_x, hi_z = -lo_x;
    for (const Vec3& v : m.mesh_O.vertices()) {
      const Vec3 p = m.X_WO * v;
      lo_x = std::min(lo_x, p.x()), hi_x = std::max(hi_x, p.x());
      lo_y = std::min(lo_y, p.y()), hi_y = std::max(hi_y, p.y());
      lo_z = std::min(lo_z, p.z()), hi_z = std::max(hi_z, p.z());
    }
    for (std::size_t i = 0; i < enc.places().size(); ++i) {
      const Vec3 p = enc.places()[i].X_WP.translation();
      const bool covers = p.x() >= lo_x - inflate && p.x() <= hi_x + inflate &&
                          p.y() >= lo_y - inflate && p.y() <= hi_y + inflate &&
                          p.z() >= lo_z - kOccupancyHeightBand && p.z() <= hi_z;
      if (covers) out[i] = false;
    }
  }
  return out;
}

}  // namespace attache::manipulation
