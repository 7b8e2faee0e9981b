#pragma once
// A quick 3D picture of a scan for documentation and sanity checks: the points seen by a
// virtual pinhole camera behind and above the sensor, closest point per pixel (z-buffer).

#include <vector>

#include "model/core/Result.h"
#include "model/core/Scan.h"
#include "model/schema/LabelSchema.h"

namespace lps {

struct ScanPreviewOptions {
  int width = 1200;
  int height = 600;
  double focal = 520.0;  // pixels
  // Camera in the sensor frame, and the point it looks at.
  double eye_x = -22.0, eye_y = -10.0, eye_z = 18.0;
  double target_x = 14.0, target_y = 2.0, target_z = -2.0;
  int splat = 2;  // points are drawn as splat x splat squares
  ScanPreviewOptions& setSize(int w, int h) {
    width = w;
    height = h;
    return *this;
  }
  ScanPreviewOptions& eye(double x, double y, double z) {
    eye_x = x;
    eye_y = y;
    eye_z = z;
    return *this;
  }
  ScanPreviewOptions& target(double x, double y, double z) {
    target_x = x;
    target_y = y;
    target_z = z;
    return *this;
  }
};

// PNG bytes; `colours` has one colour per point (points past its end are not drawn).
Result<std::vector<unsigned char>> renderScanPreviewPng(const Scan& scan,
                                                        const std::vector<Rgb>& colours,
                                                        const ScanPreviewOptions& options = {});

}  // namespace lps
