// The 3D view's camera API and its tool strokes on their own: frameBox and orbitCamera checked
// against the geometry worked by hand, and a box and a lasso drawn with mouse events.

#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>
#include <cmath>

#include "tests/widgets/StudioTestSupport.h"
#include "widgets/cloudview/PointCloudView.h"

namespace lps {
namespace {

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

CameraPose lookingAlongX() {
  CameraPose pose;
  pose.position = {-10, 0, 0};
  pose.focal_point = {0, 0, 0};
  pose.view_up = {0, 0, 1};
  return pose;
}

TEST(CloudViewCamera, FrameBoxCentresTheBoxAtThreeExtentsAlongTheViewingDirection) {
  LPS_REQUIRE_DISPLAY();
  PointCloudView view;
  view.setCamera(lookingAlongX());
  PointBounds box;
  box.add(LidarPoint{4, 2, 0, 0});
  box.add(LidarPoint{8, 4, 1, 0});  // centre (6, 3, 0.5), largest extent 4 m
  ASSERT_TRUE(view.frameBox(box));
  const CameraPose framed = view.currentCamera();
  EXPECT_NEAR(framed.focal_point[0], 6.0, 1e-9);
  EXPECT_NEAR(framed.focal_point[1], 3.0, 1e-9);
  EXPECT_NEAR(framed.focal_point[2], 0.5, 1e-9);
  // Same direction (-x from the focal point), 3 x 4 m away.
  EXPECT_NEAR(framed.position[0], 6.0 - 12.0, 1e-9);
  EXPECT_NEAR(framed.position[1], 3.0, 1e-9);
  EXPECT_NEAR(framed.position[2], 0.5, 1e-9);
  // A small box keeps the camera 4 m away; an empty one leaves it where it is.
  PointBounds small;
  small.add(LidarPoint{1, 1, 1, 0});
  ASSERT_TRUE(view.frameBox(small));
  EXPECT_NEAR(distance(view.currentCamera().position, view.currentCamera().focal_point), 4.0, 1e-9);
  const CameraPose before = view.currentCamera();
  EXPECT_FALSE(view.frameBox(PointBounds()));
  EXPECT_EQ(view.currentCamera().position, before.position);
}

TEST(CloudViewCamera, OrbitTurnsAroundTheFocalPointAboutTheViewUp) {
  LPS_REQUIRE_DISPLAY();
  PointCloudView view;
  view.setCamera(lookingAlongX());
  view.orbitCamera(90.0);
  // From (-10, 0, 0) a quarter turn about +z through the origin: onto the y axis, 10 m away.
  const CameraPose turned = view.currentCamera();
  EXPECT_NEAR(std::abs(turned.position[1]), 10.0, 1e-9);
  EXPECT_NEAR(turned.position[0], 0.0, 1e-9);
  EXPECT_NEAR(turned.position[2], 0.0, 1e-9);
  EXPECT_EQ(turned.focal_point, (std::array<double, 3>{0, 0, 0}));
  // Elevation keeps the distance and lifts the camera.
  view.orbitCamera(0.0, 30.0);
  EXPECT_NEAR(distance(view.currentCamera().position, turned.focal_point), 10.0, 1e-9);
  EXPECT_NEAR(view.currentCamera().position[2], 10.0 * std::sin(M_PI / 6), 1e-9);
}

void send(QWidget* widget, QEvent::Type type, QPointF pos, Qt::MouseButton button,
          Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QMouseEvent event(type, pos, widget->mapToGlobal(pos.toPoint()), button, buttons, modifiers);
  QApplication::sendEvent(widget, &event);
}

std::shared_ptr<ViewedScan> twoPointScan() {
  auto scan = std::make_shared<ViewedScan>();
  scan->scan.points = {LidarPoint{5, 0, 0, 0}, LidarPoint{6, 1, 0, 0}};
  return scan;
}

TEST(CloudViewTools, BoxStrokeReportsTheNormalisedRectangleAndKeepsTheCameraStill) {
  LPS_REQUIRE_DISPLAY();
  PointCloudView view;
  view.resize(400, 300);
  view.show();
  view.setScan(twoPointScan());
  const CameraPose before = view.currentCamera();
  view.setTool(CloudTool::kBox);
  std::vector<QRectF> moved, finished;
  Qt::KeyboardModifiers modifiers;
  QObject::connect(view.toolInput(), &CloudToolInput::boxMoved,
                   [&](QRectF box) { moved.push_back(box); });
  QObject::connect(view.toolInput(), &CloudToolInput::boxFinished,
                   [&](QRectF box, Qt::KeyboardModifiers m) {
                     finished.push_back(box);
                     modifiers = m;
                   });
  // Dragged from bottom-right to top-left: the rectangle comes out normalised.
  send(&view, QEvent::MouseButtonPress, {300, 200}, Qt::LeftButton, Qt::LeftButton);
  send(&view, QEvent::MouseMove, {200, 150}, Qt::NoButton, Qt::LeftButton);
  send(&view, QEvent::MouseMove, {100, 50}, Qt::NoButton, Qt::LeftButton);
  send(&view, QEvent::MouseButtonRelease, {100, 50}, Qt::LeftButton, Qt::NoButton,
       Qt::ShiftModifier);
  ASSERT_EQ(moved.size(), 2u);
  EXPECT_EQ(moved[0], QRectF(200, 150, 100, 50));
  ASSERT_EQ(finished.size(), 1u);
  EXPECT_EQ(finished[0], QRectF(100, 50, 200, 150));
  EXPECT_EQ(modifiers, Qt::ShiftModifier);
  EXPECT_FALSE(view.toolInput()->drawing());
  EXPECT_EQ(view.currentCamera().position, before.position);
}

TEST(CloudViewTools, LassoNeedsThreeVerticesAndNothingStartsWithoutAScan) {
  LPS_REQUIRE_DISPLAY();
  PointCloudView view;
  view.resize(400, 300);
  view.show();
  view.setTool(CloudTool::kLasso);
  std::vector<std::vector<float>> finished;  // xs, then ys, per lasso
  QObject::connect(view.toolInput(), &CloudToolInput::lassoFinished,
                   [&](std::vector<float> xs, std::vector<float> ys, Qt::KeyboardModifiers) {
                     finished.push_back(xs);
                     finished.push_back(ys);
                   });
  send(&view, QEvent::MouseButtonPress, {10, 10}, Qt::LeftButton, Qt::LeftButton);
  EXPECT_FALSE(view.toolInput()->drawing());  // no scan yet: the press is the camera's
  view.setScan(twoPointScan());
  send(&view, QEvent::MouseButtonPress, {10, 10}, Qt::LeftButton, Qt::LeftButton);
  send(&view, QEvent::MouseMove, {50, 10}, Qt::NoButton, Qt::LeftButton);
  send(&view, QEvent::MouseButtonRelease, {50, 10}, Qt::LeftButton, Qt::NoButton);
  EXPECT_TRUE(finished.empty());  // two vertices enclose nothing
  send(&view, QEvent::MouseButtonPress, {10, 10}, Qt::LeftButton, Qt::LeftButton);
  send(&view, QEvent::MouseMove, {50, 10}, Qt::NoButton, Qt::LeftButton);
  send(&view, QEvent::MouseMove, {50, 60}, Qt::NoButton, Qt::LeftButton);
  send(&view, QEvent::MouseButtonRelease, {50, 60}, Qt::LeftButton, Qt::NoButton);
  ASSERT_EQ(finished.size(), 2u);
  EXPECT_EQ(finished[0], (std::vector<float>{10, 50, 50}));
  EXPECT_EQ(finished[1], (std::vector<float>{10, 10, 60}));
}

}  // namespace
}  // namespace lps
