#include "widgets/cloudview/VtkActors.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

namespace lps {

vtkSmartPointer<vtkActor> makeUnlitActor(vtkPolyData* data) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLighting(false);
  return actor;
}

vtkSmartPointer<vtkCellArray> makeVertexCell(const std::vector<vtkIdType>& ids) {
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  if (!ids.empty()) cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  return cells;
}

vtkSmartPointer<vtkActor> makeSensorOriginMarker() {
  auto axes = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetNumberOfComponents(3);
  const double ends[3][3] = {{2, 0, 0}, {0, 2, 0}, {0, 0, 2}};
  const unsigned char rgb[3][3] = {{255, 60, 60}, {60, 255, 60}, {80, 120, 255}};
  for (int a = 0; a < 3; ++a) {
    const vtkIdType ids[2] = {points->InsertNextPoint(0, 0, 0), points->InsertNextPoint(ends[a])};
    lines->InsertNextCell(2, ids);
    colours->InsertNextTypedTuple(rgb[a]);
  }
  axes->SetPoints(points);
  axes->SetLines(lines);
  axes->GetCellData()->SetScalars(colours);
  vtkSmartPointer<vtkActor> actor = makeUnlitActor(axes);
  actor->GetMapper()->SetScalarModeToUseCellData();
  actor->GetProperty()->SetLineWidth(3.0);
  return actor;
}

}  // namespace lps
