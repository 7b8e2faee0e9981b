#pragma once
// Shows a colourised range image: each row stretched to a few screen pixels (adjustable), zoom
// with the wheel, pan by dragging. It reports the pixel under the mouse and clicks, and draws
// the hover and selection markers it is given; it holds no scan data of its own.
// Horizontally it shows one image column per screen pixel (an integer number of screen pixels
// per column when the widget is wider than the image) and scrolls, so that a brush stays round:
// fitting 2048 columns into a 1000-pixel window made it a 2.5-pixel-wide ellipse. Fit-to-width
// stays a choice. A hover marker set from elsewhere (the 3D cursor) scrolls into view.

#include <QImage>
#include <QPointF>
#include <QWidget>
#include <vector>

#include "model/schema/LabelSchema.h"

namespace lps {

// What the left button does; the middle button always pans.
enum class RangeTool { kNone, kBrush, kLasso, kFill };
enum class RangeScale { kWholePixels, kFitWidth };

class RangeImageView : public QWidget {
  Q_OBJECT
 public:
  explicit RangeImageView(QWidget* parent = nullptr);

  // `pixels` holds height x width colours, row-major.
  void setImage(const std::vector<Rgb>& pixels, int height, int width);
  const QImage& image() const { return image_; }
  int imageHeight() const { return image_.height(); }
  int imageWidth() const { return image_.width(); }

  void setRowStretch(int screen_pixels_per_row);
  int rowStretch() const { return row_stretch_; }
  // Zoom multiplies the base scale (whole pixels or fit to width); it keeps the point under
  // `anchor` in place.
  void setZoom(double zoom, QPointF anchor);
  double zoom() const { return zoom_; }
  // Zoom 1; whole pixels: centred on the middle column (straight ahead), fit: from the left.
  void resetView();
  void setScaleMode(RangeScale mode);
  RangeScale scaleMode() const { return scale_mode_; }
  double columnScale() const;  // screen pixels per image column
  double rowScale() const;     // screen pixels per image row
  // Horizontal scrolling: the image's drawn width and how far its left edge is scrolled past
  // the widget's left edge (screen pixels).
  double contentWidth() const;
  double horizontalOffset() const { return -offset_.x(); }
  void setHorizontalOffset(double scrolled);
  // Scrolls (keeping the zoom) so that the pixel's column is in the middle, when it is not on
  // screen now.
  void ensurePixelVisible(int pixel);

  void setHoverMarker(int pixel);  // -1 none
  void setSelectedPixels(std::vector<int> pixels);
  int hoverMarker() const { return hover_pixel_; }
  const std::vector<int>& selectedPixels() const { return selected_pixels_; }

  // Repaints only the given pixels (after an edit changed their points).
  void setPixelColours(const std::vector<int>& pixels, const std::vector<Rgb>& colours);

  void setTool(RangeTool tool);
  RangeTool tool() const { return tool_; }
  void setBrushRadius(float image_pixels);
  float brushRadius() const { return brush_radius_; }
  // Image coordinates (x = column, y = row, pixel centres at +0.5) of a widget position.
  QPointF imagePosition(QPointF widget_pos) const;

  // Image pixel index under a widget position, -1 outside the image.
  int pixelAt(QPointF widget_pos) const;
  // Widget position of a pixel's centre.
  QPointF pixelCentre(int pixel) const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  void pixelHovered(int pixel);  // -1 when the mouse leaves the image
  void pixelClicked(int pixel);
  // Brush tool: a stroke is a press, moves with the button down, and a release.
  void brushPressed(int row, int col, Qt::KeyboardModifiers modifiers);
  void brushMoved(int row, int col);
  void brushReleased();
  // Lasso tool: the closed outline in image coordinates.
  void lassoFinished(std::vector<float> xs, std::vector<float> ys, Qt::KeyboardModifiers modifiers);
  // Fill tool: a click on the seed pixel.
  void fillRequested(int row, int col, Qt::KeyboardModifiers modifiers);
  // Ctrl + wheel while a tool is active, in wheel steps.
  void brushRadiusWheel(int steps);
  // Zoom, scroll, scale mode or size changed (the panel's scroll bar follows).
  void viewChanged();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void leaveEvent(QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  QRectF pixelRect(int pixel) const;

  QImage image_;
  int row_stretch_ = 4;
  RangeScale scale_mode_ = RangeScale::kWholePixels;
  double zoom_ = 1.0;
  QPointF offset_{0.0, 0.0};  // screen position of the image's top-left corner
  int hover_pixel_ = -1;
  std::vector<int> selected_pixels_;
  bool dragging_ = false;
  bool dragged_ = false;
  QPointF press_pos_;
  QPointF press_offset_;
  RangeTool tool_ = RangeTool::kNone;
  float brush_radius_ = 5.f;
  bool drawing_ = false;
  QPointF cursor_{-1.0, -1.0};
  std::vector<float> lasso_xs_, lasso_ys_;
};

}  // namespace lps
