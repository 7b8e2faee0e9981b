#pragma once
// Shows a colourised range image, each row stretched to a few screen pixels.

#include <QImage>
#include <QWidget>
#include <vector>

#include "model/schema/LabelSchema.h"

namespace lps {

class RangeImageView : public QWidget {
  Q_OBJECT
 public:
  explicit RangeImageView(QWidget* parent = nullptr);

  // `pixels` holds height x width colours, row-major.
  void setImage(const std::vector<Rgb>& pixels, int height, int width);
  void setRowStretch(int screen_pixels_per_row);
  const QImage& image() const { return image_; }
  QSize sizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QImage image_;
  int row_stretch_ = 4;
};

}  // namespace lps
