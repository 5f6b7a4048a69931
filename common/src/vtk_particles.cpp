#include "bfsph/vtk_particles.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "bfsph/vtk_xml.hpp"

namespace bfsph {

namespace {

template <class Array, class T>
void add_scalar(vtkUnstructuredGrid* grid, const char* name, std::span<const T> values) {
  if (values.empty()) return;
  vtkNew<Array> array;
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  grid->GetPointData()->AddArray(array);
}

}  // namespace

void write_particles_vtu(const std::filesystem::path& path, const VtkParticleFields& f) {
  const auto n = static_cast<vtkIdType>(f.x.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(n, n);
  for (vtkIdType i = 0; i < n; ++i) {
    points->SetPoint(i, f.x[static_cast<std::size_t>(i)], f.y[static_cast<std::size_t>(i)], 0.0);
    cells->InsertNextCell(1, &i);
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->SetCells(VTK_VERTEX, cells);
  vtkNew<vtkDoubleArray> velocity;
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    velocity->SetTuple3(i, f.u[k], f.v[k], 0.0);
  }
  grid->GetPointData()->AddArray(velocity);
  add_scalar<vtkDoubleArray>(grid, "pressure", f.p);
  add_scalar<vtkDoubleArray>(grid, "xi", f.xi);
  add_scalar<vtkDoubleArray>(grid, "zeta", f.zeta);
  add_scalar<vtkIntArray>(grid, "kind", f.kind);
  add_scalar<vtkIntArray>(grid, "free_surface", f.free_surface);
  add_scalar<vtkTypeInt64Array>(grid, "id", f.id);
  add_scalar<vtkDoubleArray>(grid, "volume", f.volume);
  write_vtk_xml<vtkXMLUnstructuredGridWriter>(path, grid, "the particles");
}

}  // namespace bfsph
