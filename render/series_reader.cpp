// render/series_reader.cpp: .pvd by vtkXMLDataParser; .vtu/.vti by VTK's readers.
#include "render/series_reader.hpp"

#include <cstdlib>
#include <stdexcept>
#include <type_traits>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "render/output_fields.hpp"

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

// The data set of a VTK XML file read by Reader; throws naming `what`.
template <class Reader>
auto read_xml(const std::string& path, const char* what) {
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<std::remove_pointer_t<decltype(reader->GetOutput())>> data = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || !data)
    throw std::runtime_error(std::string("cannot read ") + what + " from " + path);
  return data;
}

// The table's arrays that the file holds (components 0 and 1 of a vector).
template <class Array, std::size_t N, class Data>
void read_arrays(const Array (&arrays)[N], vtkFieldData* in, Data& d) {
  for (const Array& a : arrays) {
    d.*a.data_x = column(in, a.vtk, 0);
    if (a.y) d.*a.data_y = column(in, a.vtk, 1);
  }
}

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

ParticleData load_particles(const std::string& vtu_path) {
  const auto grid = read_xml<vtkXMLUnstructuredGridReader>(vtu_path, "particles");
  if (!grid->GetPoints()) throw std::runtime_error("cannot read particles from " + vtu_path);
  ParticleData d;
  d.time = field_value(grid, "TimeValue");
  d.width = field_value(grid, "bed_size", 0);
  d.height = field_value(grid, "bed_size", 1);
  const vtkIdType n = grid->GetNumberOfPoints();
  d.x.resize(n);
  d.y.resize(n);
  std::vector<double> z(n);
  bool across_the_gap = false;  // spheres: some z off the plane
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    grid->GetPoint(i, p);
    d.x[i] = p[0];
    d.y[i] = p[1];
    z[i] = p[2];
    across_the_gap = across_the_gap || p[2] != 0.0;
  }
  vtkPointData* pd = grid->GetPointData();
  const std::vector<double> diameter = column(pd, "diameter");
  d.diameter = diameter.empty() ? 0.0 : diameter[0];
  read_arrays(kParticleArrays, pd, d);
  if (across_the_gap) {
    d.z = std::move(z);
    if (!d.vx.empty()) d.vz = column(pd, "velocity", 2);
  }
  d.id = int_column(pd, "id");
  d.contacts = int_column(pd, kContactsField);
  return d;
}

FieldData load_fields(const std::string& vti_path) {
  const auto image = read_xml<vtkXMLImageDataReader>(vti_path, "fields");
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2) throw std::runtime_error("cannot read fields from " + vti_path);
  FieldData d;
  d.time = field_value(image, "TimeValue");
  d.nx = dims[0] - 1;
  d.ny = dims[1] - 1;
  d.dx = image->GetSpacing()[0];
  d.dy = image->GetSpacing()[1];
  vtkCellData* cd = image->GetCellData();
  read_arrays(kFieldArrays, cd, d);
  return d;
}

}  // namespace bubblebed::render
