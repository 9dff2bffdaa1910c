// render/series_reader.cpp: .pvd by vtkXMLDataParser; .vtu/.vti by VTK's readers.
#include "render/series_reader.hpp"

#include <cstdlib>
#include <stdexcept>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

namespace bubblebed::render {

namespace {

// Component c of every tuple of `name` in `data`; empty when absent.
std::vector<double> column(vtkFieldData* data, const char* name, int c = 0) {
  std::vector<double> out;
  vtkDataArray* a = data->GetArray(name);
  if (!a || c >= a->GetNumberOfComponents()) return out;
  out.resize(a->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i) out[i] = a->GetComponent(i, c);
  return out;
}

std::vector<int> int_column(vtkFieldData* data, const char* name) {
  std::vector<double> v = column(data, name);
  return std::vector<int>(v.begin(), v.end());
}

// Entry `index` of a one-component field-data array; 0 when absent.
double field_value(vtkDataObject* data, const char* name, vtkIdType index = 0) {
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  if (!a || index >= a->GetNumberOfTuples()) return 0.0;
  return a->GetComponent(index, 0);
}

const double* or_null(const std::vector<double>& v) { return v.empty() ? nullptr : v.data(); }
const int* or_null(const std::vector<int>& v) { return v.empty() ? nullptr : v.data(); }

}  // namespace

std::vector<SeriesEntry> read_pvd(const std::string& pvd_path) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(pvd_path.c_str());
  if (!parser->Parse()) throw std::runtime_error("not valid XML: " + pvd_path);
  vtkXMLDataElement* root = parser->GetRootElement();
  vtkXMLDataElement* collection = root ? root->FindNestedElementWithName("Collection") : nullptr;
  if (!collection || std::string(root->GetName()) != "VTKFile")
    throw std::runtime_error("not a VTK collection: " + pvd_path);
  std::vector<SeriesEntry> entries;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = collection->GetNestedElement(i);
    const char* time = e->GetAttribute("timestep");
    const char* file = e->GetAttribute("file");
    if (std::string(e->GetName()) != "DataSet" || !time || !file)
      throw std::runtime_error("bad DataSet entry " + std::to_string(i) + " in " + pvd_path);
    entries.push_back({std::strtod(time, nullptr), file});
  }
  return entries;
}

ParticleFrame ParticleData::frame() const {
  ParticleFrame f;
  f.time = time;
  f.n = x.size();
  f.diameter = diameter;
  f.width = width;
  f.height = height;
  f.x = or_null(x);
  f.y = or_null(y);
  f.vx = or_null(vx);
  f.vy = or_null(vy);
  f.omega = or_null(omega);
  f.local_porosity = or_null(local_porosity);
  f.drag_x = or_null(drag_x);
  f.drag_y = or_null(drag_y);
  f.id = or_null(id);
  f.contacts = or_null(contacts);
  return f;
}

FieldFrame FieldData::frame() const {
  FieldFrame f;
  f.time = time;
  f.nx = nx;
  f.ny = ny;
  f.dx = dx;
  f.dy = dy;
  f.porosity = or_null(porosity);
  f.solids_fraction = or_null(solids_fraction);
  f.gas_u = or_null(gas_u);
  f.gas_v = or_null(gas_v);
  f.pressure = or_null(pressure);
  f.beta = or_null(beta);
  f.particle_u = or_null(particle_u);
  f.particle_v = or_null(particle_v);
  return f;
}

ParticleData load_particles(const std::string& vtu_path) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(vtu_path.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || !grid || !grid->GetPoints())
    throw std::runtime_error("cannot read particles from " + vtu_path);
  ParticleData d;
  d.time = field_value(grid, "TimeValue");
  d.width = field_value(grid, "bed_size", 0);
  d.height = field_value(grid, "bed_size", 1);
  const vtkIdType n = grid->GetNumberOfPoints();
  d.x.resize(n);
  d.y.resize(n);
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    grid->GetPoint(i, p);
    d.x[i] = p[0];
    d.y[i] = p[1];
  }
  vtkPointData* pd = grid->GetPointData();
  const std::vector<double> diameter = column(pd, "diameter");
  d.diameter = diameter.empty() ? 0.0 : diameter[0];
  d.vx = column(pd, "velocity", 0);
  d.vy = column(pd, "velocity", 1);
  d.omega = column(pd, "angular_velocity");
  d.local_porosity = column(pd, "local_porosity");
  d.drag_x = column(pd, "drag_force", 0);
  d.drag_y = column(pd, "drag_force", 1);
  d.id = int_column(pd, "id");
  d.contacts = int_column(pd, "contacts");
  return d;
}

FieldData load_fields(const std::string& vti_path) {
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(vti_path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  if (reader->GetErrorCode() != 0 || dims[0] < 2 || dims[1] < 2)
    throw std::runtime_error("cannot read fields from " + vti_path);
  FieldData d;
  d.time = field_value(image, "TimeValue");
  d.nx = dims[0] - 1;
  d.ny = dims[1] - 1;
  d.dx = image->GetSpacing()[0];
  d.dy = image->GetSpacing()[1];
  vtkCellData* cd = image->GetCellData();
  d.porosity = column(cd, "porosity");
  d.solids_fraction = column(cd, "solids_fraction");
  d.gas_u = column(cd, "gas_velocity", 0);
  d.gas_v = column(cd, "gas_velocity", 1);
  d.pressure = column(cd, "pressure");
  d.beta = column(cd, "beta");
  d.particle_u = column(cd, "particle_velocity", 0);
  d.particle_v = column(cd, "particle_velocity", 1);
  return d;
}

}  // namespace bubblebed::render
