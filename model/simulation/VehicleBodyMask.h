#pragma once
// Where the KITTI recording car's own body hides the ground from its roof-mounted HDL-64E: the
// bonnet ahead, the boot and two rear posts behind, a mast on the right and smaller parts, on
// the lowest 24 beams. Measured on six real scans from two drives in ../shared/data
// (SemanticKITTI 00 frames 0-2, KITTI object 000000, 000001 and 004139): per beam and 4-degree
// yaw sector, the share of firings that return nothing because the car is in the way.

namespace lps {

// Share of firings (0, 0.5 or 1) of `beam` (0 = top) at `yaw_degrees` (0 = ahead,
// counter-clockwise, [0, 360)) that the car's body blocks. 0 for beams it cannot reach.
double kittiBodyBlockedShare(int beam, double yaw_degrees);

}  // namespace lps
