#pragma once
// Ground effect by the method of images (seed §3.2): a level ground plane z = z_g of the wake
// frame (z down) is made a stream surface by mirroring every vortex segment about it with the
// opposite circulation. The mirrored segment A'B' (A' = A reflected) carries −Γ, so a segment
// parallel to the ground has the opposite-sign image of the 2-D image vortex, and one normal to
// it continues through the plane with the same sense; on the plane the normal velocities of
// segment and image cancel exactly.
#include "rotorwake/solver/biot_savart.h"

namespace rotorwake::solver {

// Appends the images of `segments` about the plane z = ground_z_m to `out` (same core radii).
void AppendGroundImages(const SegmentArrays& segments, double ground_z_m, SegmentArrays* out);

}  // namespace rotorwake::solver
