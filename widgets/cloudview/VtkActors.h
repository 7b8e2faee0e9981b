#pragma once
// Small VTK building blocks shared by the 3D view's layers.

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <vector>

class vtkActor;
class vtkCellArray;
class vtkPolyData;

namespace lps {

// An unlit actor drawing `data` in its direct RGB scalars.
vtkSmartPointer<vtkActor> makeUnlitActor(vtkPolyData* data);
// One poly-vertex cell over `ids`: one cell draws as fast as many and rebuilds in one pass.
vtkSmartPointer<vtkCellArray> makeVertexCell(const std::vector<vtkIdType>& ids);
// The sensor frame's axes at the origin, 2 m long: x red, y green, z blue.
vtkSmartPointer<vtkActor> makeSensorOriginMarker();

}  // namespace lps
