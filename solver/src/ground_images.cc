#include "rotorwake/solver/ground_images.h"

namespace rotorwake::solver {

void AppendGroundImages(const SegmentArrays& segments, double ground_z_m, SegmentArrays* out) {
  const std::size_t n = segments.size();
  out->reserve(out->size() + n);
  for (std::size_t i = 0; i < n; ++i) {
    out->push_back({segments.ax[i], segments.ay[i], 2.0 * ground_z_m - segments.az[i]},
                   {segments.bx[i], segments.by[i], 2.0 * ground_z_m - segments.bz[i]},
                   -segments.gamma_m2_s[i], segments.core_radius_m[i]);
  }
}

}  // namespace rotorwake::solver
