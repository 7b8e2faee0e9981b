#pragma once
// Shared by the annotator GUI tests of issue 19 (items 6, 7, 12, 14): a rectangle drawn with the
// range-image lasso and the points an edit changed.

#include <QPointF>
#include <vector>

#include "tests/widgets/StudioDatasets.h"
#include "widgets/rangeview/RangeImageView.h"

namespace lps::test {

// A lasso rectangle between two widget positions, through mouse events.
inline void lassoRectangle(RangeImageView* view, QPointF a, QPointF b,
                           Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  const std::vector<QPointF> corners = {a, QPointF(b.x(), a.y()), b, QPointF(a.x(), b.y())};
  sendMouse(view, QEvent::MouseButtonPress, corners[0], Qt::LeftButton, Qt::LeftButton, modifiers);
  for (std::size_t k = 1; k < corners.size(); ++k) {
    sendMouse(view, QEvent::MouseMove, corners[k], Qt::NoButton, Qt::LeftButton);
  }
  sendMouse(view, QEvent::MouseButtonRelease, corners.back(), Qt::LeftButton, Qt::NoButton,
            modifiers);
}

// Indices where two label vectors differ.
inline std::vector<uint32_t> changedPoints(const std::vector<uint32_t>& before,
                                           const std::vector<uint32_t>& after) {
  std::vector<uint32_t> out;
  for (std::size_t i = 0; i < before.size() && i < after.size(); ++i) {
    if (before[i] != after[i]) out.push_back(static_cast<uint32_t>(i));
  }
  return out;
}

// The image column shown in the middle of the range view now.
inline int middleColumn(const RangeImageView* view) {
  return static_cast<int>(view->imagePosition(QPointF(view->width() / 2.0, 0.0)).x());
}

}  // namespace lps::test
