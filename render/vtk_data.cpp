// render/vtk_data.cpp: copies of the selected arrays into VTK arrays.
#include "render/vtk_data.hpp"

#include <initializer_list>
#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSetAttributes.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include "render/output_fields.hpp"

namespace bubblebed::render {

namespace {

vtkSmartPointer<vtkFloatArray> scalars(const char* name, const double* v, vtkIdType n) {
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, static_cast<float>(v[i]));
  return a;
}

// (u, v, 0) per entry.
vtkSmartPointer<vtkFloatArray> vectors(const char* name, const double* u, const double* v,
                                       vtkIdType n) {
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(n);
  float* out = a->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i) {
    out[3 * i + 0] = static_cast<float>(u[i]);
    out[3 * i + 1] = static_cast<float>(v[i]);
    out[3 * i + 2] = 0.0f;
  }
  return a;
}

vtkSmartPointer<vtkIntArray> integers(const char* name, const int* v, vtkIdType n) {
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) a->SetValue(i, v[i]);
  return a;
}

// Both components or neither: a half-given vector is a caller error.
bool have_vector(const double* u, const double* v, const char* name) {
  if ((u == nullptr) != (v == nullptr))
    throw std::invalid_argument(std::string("vtk_data: only one component of ") + name +
                                " is given");
  return u != nullptr;
}

// The table's arrays that the frame holds, as VTK arrays.
template <class Array, std::size_t N, class Frame>
void add_arrays(const Array (&arrays)[N], const Frame& f, vtkIdType n, vtkDataSetAttributes* out) {
  for (const Array& a : arrays) {
    if (!a.y) {
      if (f.*a.x) out->AddArray(scalars(a.vtk, f.*a.x, n));
    } else if (have_vector(f.*a.x, f.*a.y, a.vtk)) {
      out->AddArray(vectors(a.vtk, f.*a.x, f.*a.y, n));
    }
  }
}

void add_field_data(vtkDataObject* data, const char* name, std::initializer_list<double> v) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  for (double x : v) a->InsertNextValue(x);
  data->GetFieldData()->AddArray(a);
}

}  // namespace

vtkSmartPointer<vtkUnstructuredGrid> particles_to_vtk(const ParticleFrame& f) {
  if (!f.x || !f.y) throw std::invalid_argument("vtk_data: particle positions are required");
  const vtkIdType n = static_cast<vtkIdType>(f.n);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  float* xyz = static_cast<float*>(points->GetVoidPointer(0));
  for (vtkIdType i = 0; i < n; ++i) {
    xyz[3 * i + 0] = static_cast<float>(f.x[i]);
    xyz[3 * i + 1] = static_cast<float>(f.y[i]);
    xyz[3 * i + 2] = f.z ? static_cast<float>(f.z[i]) : 0.0f;
  }
  // One vertex cell per particle: offsets 0..n, connectivity 0..n-1.
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i <= n; ++i) offsets->SetValue(i, i);
  for (vtkIdType i = 0; i < n; ++i) connectivity->SetValue(i, i);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);

  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->SetCells(VTK_VERTEX, cells);
  add_field_data(grid, "TimeValue", {f.time});
  add_field_data(grid, "bed_size", {f.width, f.height});
  vtkPointData* pd = grid->GetPointData();
  if (f.id) pd->AddArray(integers("id", f.id, n));
  {
    auto d = vtkSmartPointer<vtkFloatArray>::New();
    d->SetName("diameter");
    d->SetNumberOfValues(n);
    d->Fill(static_cast<float>(f.diameter));
    pd->AddArray(d);
  }
  add_arrays(kParticleArrays, f, n, pd);
  if (f.vz)
    if (auto* v = vtkFloatArray::SafeDownCast(pd->GetArray("velocity")))
      for (vtkIdType i = 0; i < n; ++i) v->SetComponent(i, 2, f.vz[i]);
  if (f.contacts) pd->AddArray(integers(kContactsField, f.contacts, n));
  return grid;
}

vtkSmartPointer<vtkImageData> fields_to_vtk(const FieldFrame& f, const FieldExport& options) {
  if (f.nx <= 0 || f.ny <= 0 || f.dx <= 0.0 || f.dy <= 0.0)
    throw std::invalid_argument("vtk_data: the grid size must be positive");
  const vtkIdType n = static_cast<vtkIdType>(f.nx) * f.ny;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(f.nx + 1, f.ny + 1, 1);
  image->SetSpacing(f.dx, f.dy, 1.0);
  image->SetOrigin(0.0, 0.0, 0.0);
  add_field_data(image, "TimeValue", {f.time});
  vtkCellData* cd = image->GetCellData();
  add_arrays(kFieldArrays, f, n, cd);
  if (f.porosity && options.bubble_mask) {
    vtkNew<vtkUnsignedCharArray> bubble;
    bubble->SetName(kBubbleField);
    bubble->SetNumberOfValues(n);
    for (vtkIdType k = 0; k < n; ++k)
      bubble->SetValue(k, f.porosity[k] > options.bubble_threshold ? 1 : 0);
    cd->AddArray(bubble);
  }
  return image;
}

}  // namespace bubblebed::render
