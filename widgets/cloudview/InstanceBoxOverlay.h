#pragma once
// The 3D view's instance boxes: one wire box per instance in its class colour, with a
// "class id" tag above it. Tags can be held back while the camera moves (they are the
// costliest thing to draw per item in software GL).

#include <vtkSmartPointer.h>

#include <vector>

#include "model/schema/LabelSchema.h"
#include "model/viewing/InstanceBoxes.h"

class vtkActor;
class vtkBillboardTextActor3D;
class vtkPolyData;
class vtkRenderer;

namespace lps {

class InstanceBoxOverlay {
 public:
  explicit InstanceBoxOverlay(vtkRenderer* renderer);
  ~InstanceBoxOverlay();

  void setBoxes(const std::vector<InstanceBox>& boxes, const LabelSchema& schema);
  void setVisible(bool visible);
  bool visible() const { return visible_; }
  void setTagsHeldBack(bool held_back);
  std::size_t count() const { return tags_.size(); }

 private:
  void applyVisibility();

  vtkRenderer* renderer_;
  vtkSmartPointer<vtkPolyData> lines_;
  vtkSmartPointer<vtkActor> actor_;
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> tags_;
  bool visible_ = true;
  bool tags_held_back_ = false;
};

}  // namespace lps
