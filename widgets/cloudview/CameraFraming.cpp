#include "widgets/cloudview/CameraFraming.h"

#include "model/annotation/PointBounds.h"
#include "widgets/cloudview/PointCloudView.h"

namespace lps {

bool framePoints(PointCloudView* view, const Scan& scan, const std::vector<uint32_t>& points) {
  return view->frameBox(pointBounds(scan, points));
}

}  // namespace lps
