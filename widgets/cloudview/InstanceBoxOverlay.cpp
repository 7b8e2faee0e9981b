#include "widgets/cloudview/InstanceBoxOverlay.h"

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <string>

#include "widgets/cloudview/VtkActors.h"

namespace lps {

InstanceBoxOverlay::InstanceBoxOverlay(vtkRenderer* renderer) : renderer_(renderer) {
  lines_ = vtkSmartPointer<vtkPolyData>::New();
  actor_ = makeUnlitActor(lines_);
  actor_->GetMapper()->SetScalarModeToUseCellData();
  actor_->GetProperty()->SetLineWidth(2.0);
  renderer_->AddActor(actor_);
}

InstanceBoxOverlay::~InstanceBoxOverlay() = default;

void InstanceBoxOverlay::setBoxes(const std::vector<InstanceBox>& boxes,
                                  const LabelSchema& schema) {
  for (auto& tag : tags_) renderer_->RemoveActor(tag);
  tags_.clear();
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetNumberOfComponents(3);
  // Corner k has x from bit 0, y from bit 1, z from bit 2; the 12 edges join corners one bit apart.
  static const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                   {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (const InstanceBox& box : boxes) {
    vtkIdType corner[8];
    for (int k = 0; k < 8; ++k) {
      corner[k] = points->InsertNextPoint((k & 1) ? box.max[0] : box.min[0],
                                          (k & 2) ? box.max[1] : box.min[1],
                                          (k & 4) ? box.max[2] : box.min[2]);
    }
    const Rgb c = schema.rawColour(box.semantic);
    const unsigned char rgb[3] = {c.r, c.g, c.b};
    for (const auto& e : edges) {
      const vtkIdType ids[2] = {corner[e[0]], corner[e[1]]};
      lines->InsertNextCell(2, ids);
      colours->InsertNextTypedTuple(rgb);
    }
    auto tag = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    tag->SetInput((schema.rawName(box.semantic) + " " + std::to_string(box.instance)).c_str());
    tag->SetPosition(0.5 * (box.min[0] + box.max[0]), 0.5 * (box.min[1] + box.max[1]),
                     box.max[2] + 0.3);
    tag->GetTextProperty()->SetFontSize(13);
    tag->GetTextProperty()->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
    tag->GetTextProperty()->SetJustificationToCentered();
    renderer_->AddActor(tag);
    tags_.push_back(tag);
  }
  lines_->SetPoints(points);
  lines_->SetLines(lines);
  lines_->GetCellData()->SetScalars(colours);
  lines_->Modified();
  applyVisibility();
}

void InstanceBoxOverlay::setVisible(bool visible) {
  visible_ = visible;
  applyVisibility();
}

void InstanceBoxOverlay::setTagsHeldBack(bool held_back) {
  tags_held_back_ = held_back;
  applyVisibility();
}

void InstanceBoxOverlay::applyVisibility() {
  actor_->SetVisibility(visible_);
  for (auto& tag : tags_) tag->SetVisibility(visible_ && !tags_held_back_);
}

}  // namespace lps
