#include "vtkPiecewiseSceneSource.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <cmath>

vtkStandardNewMacro(vtkPiecewiseSceneSource);

//------------------------------------------------------------------------------
vtkPiecewiseSceneSource::vtkPiecewiseSceneSource()
  : Resolution(16)
  , CellScalars(false)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkPiecewiseSceneSource::~vtkPiecewiseSceneSource() = default;

//------------------------------------------------------------------------------
double vtkPiecewiseSceneSource::Field(double x, double y, double z)
{
  const double r2 = x * x + y * y + z * z;
  return std::exp(-2.0 * r2) * (0.6 + 0.4 * std::sin(3.0 * x + 2.0 * y - z));
}

//------------------------------------------------------------------------------
void vtkPiecewiseSceneSource::ConfigureProperty(vtkVolumeProperty* property)
{
  vtkPiecewiseSceneSource::ConfigureProperty(property, 0.0, 1.0, 0.2);
}

//------------------------------------------------------------------------------
void vtkPiecewiseSceneSource::ConfigureProperty(
  vtkVolumeProperty* property, double lo, double hi, double unitDistance)
{
  if (!property)
  {
    return;
  }
  auto at = [lo, hi](double f) { return lo + f * (hi - lo); };
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(at(0.0), 0.05, 0.1, 0.6);
  color->AddRGBPoint(at(0.3), 0.1, 0.8, 0.9);
  color->AddRGBPoint(at(0.65), 1.0, 0.9, 0.2);
  color->AddRGBPoint(at(1.0), 0.9, 0.1, 0.05);
  // Opacity nodes that do not line up with the colour nodes, and a spike
  // 4 % of the range wide.
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(at(0.1), 0.0);
  opacity->AddPoint(at(0.45), 0.6);
  opacity->AddPoint(at(0.68), 0.4);
  opacity->AddPoint(at(0.7), 1.0);
  opacity->AddPoint(at(0.72), 0.4);
  opacity->AddPoint(at(0.9), 0.8);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(unitDistance);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
}

//------------------------------------------------------------------------------
int vtkPiecewiseSceneSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  const int n = this->Resolution;
  const int np = n + 1;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(np) * np * np);
  vtkNew<vtkDoubleArray> field;
  field->SetName("Field");
  auto coord = [n](int i) { return -1.0 + 2.0 * i / n; };
  auto pid = [np](int i, int j, int k) { return (static_cast<vtkIdType>(k) * np + j) * np + i; };
  if (!this->CellScalars)
  {
    field->SetNumberOfTuples(points->GetNumberOfPoints());
  }
  for (int k = 0; k < np; ++k)
  {
    for (int j = 0; j < np; ++j)
    {
      for (int i = 0; i < np; ++i)
      {
        const double x = coord(i), y = coord(j), z = coord(k);
        points->SetPoint(pid(i, j, k), x, y, z);
        if (!this->CellScalars)
        {
          field->SetValue(pid(i, j, k), Field(x, y, z));
        }
      }
    }
  }
  // Six tetrahedra per hexahedron, one per monotone path 000 -> 111 (Kuhn):
  // the same split in every cube, so shared faces match.
  static const int paths[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 },
    { 2, 0, 1 }, { 2, 1, 0 } };
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(6 * n * n * n, 24 * n * n * n);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        for (const auto& path : paths)
        {
          int v[3] = { i, j, k };
          vtkIdType ids[4];
          ids[0] = pid(v[0], v[1], v[2]);
          for (int s = 0; s < 3; ++s)
          {
            ++v[path[s]];
            ids[s + 1] = pid(v[0], v[1], v[2]);
          }
          cells->InsertNextCell(4, ids);
          if (this->CellScalars)
          {
            double c[3] = { 0, 0, 0 };
            for (vtkIdType id : ids)
            {
              double p[3];
              points->GetPoint(id, p);
              c[0] += 0.25 * p[0];
              c[1] += 0.25 * p[1];
              c[2] += 0.25 * p[2];
            }
            field->InsertNextValue(Field(c[0], c[1], c[2]));
          }
        }
      }
    }
  }
  output->SetPoints(points);
  output->SetCells(VTK_TETRA, cells);
  if (this->CellScalars)
  {
    output->GetCellData()->SetScalars(field);
  }
  else
  {
    output->GetPointData()->SetScalars(field);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkPiecewiseSceneSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "CellScalars: " << this->CellScalars << "\n";
}
