// Series written by render/series_writer.hpp and read back with VTK's own
// readers (vtkXMLUnstructuredGridReader, vtkXMLImageDataReader) and XML
// parser: the same positions, velocities and fields to float precision,
// binary appended zlib-compressed files, and a .pvd that is valid XML with
// increasing times naming only existing files, also on restart.
#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "render/series_reader.hpp"
#include "render/series_writer.hpp"
#include "tests/render/render_test_support.hpp"

namespace fs = std::filesystem;
using namespace bubblebed::render;

namespace {

struct Particles {
  explicit Particles(std::size_t n, unsigned seed = 3) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      x.push_back(0.09 * u(rng));
      y.push_back(0.5 * u(rng));
      vx.push_back(u(rng) - 0.5);
      vy.push_back(2.0 * u(rng) - 1.0);
      omega.push_back(300.0 * (u(rng) - 0.5));
      eps.push_back(0.4 + 0.6 * u(rng));
      fx.push_back(1e-5 * u(rng));
      fy.push_back(2e-5 * u(rng));
      id.push_back(static_cast<int>(n - i));
      contacts.push_back(static_cast<int>(i % 7));
    }
  }
  ParticleFrame frame(double time) const {
    ParticleFrame f{time, x.size(), 1.545e-3, 0.09, 0.5, x.data(), y.data(), vx.data(),
                    vy.data(), omega.data(), eps.data(), fx.data(), fy.data(), id.data(),
                    contacts.data()};
    return f;
  }
  std::vector<double> x, y, vx, vy, omega, eps, fx, fy;
  std::vector<int> id, contacts;
};

struct Fields {
  Fields() : eps(nx * ny), p(nx * ny), u(nx * ny), v(nx * ny) {
    for (int k = 0; k < nx * ny; ++k) {
      eps[k] = 0.4 + 0.6 * std::fmod(0.618034 * k, 1.0);
      p[k] = 6000.0 - 11.0 * k;
      u[k] = std::sin(0.1 * k);
      v[k] = 0.9 + std::cos(0.3 * k);
    }
  }
  FieldFrame frame(double time) const {
    FieldFrame f{time, nx, ny, 0.09 / nx, 0.5 / ny};
    f.porosity = eps.data();
    f.pressure = p.data();
    f.gas_u = u.data();
    f.gas_v = v.data();
    return f;
  }
  int nx = 20, ny = 108;
  std::vector<double> eps, p, u, v;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct PvdEntry {
  double time;
  std::string file;
};

// The .pvd parsed by VTK's XML parser, not by render/.
std::vector<PvdEntry> parse_pvd(const std::string& path) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  EXPECT_EQ(parser->Parse(), 1) << path << " is not valid XML:\n" << slurp(path);
  std::vector<PvdEntry> out;
  vtkXMLDataElement* root = parser->GetRootElement();
  if (!root) return out;
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  if (!collection) return out;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = collection->GetNestedElement(i);
    out.push_back({std::stod(e->GetAttribute("timestep")), e->GetAttribute("file")});
  }
  return out;
}

void expect_valid_collection(const fs::path& dir, const std::string& name) {
  const auto entries = parse_pvd((dir / (name + ".pvd")).string());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (i > 0) {
      EXPECT_GT(entries[i].time, entries[i - 1].time);
    }
    EXPECT_TRUE(fs::exists(dir / entries[i].file)) << entries[i].file;
  }
}

vtkDataArray* array_of(vtkFieldData* data, const char* name) {
  vtkDataArray* a = data->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a;
}

}  // namespace

TEST(SeriesWriter, ParticlesReadBackByVtkEqualToFloatPrecision) {
  const fs::path dir = bubblebed::render::test::fresh_dir("series_particles");
  const Particles p(500);
  SeriesWriter writer(dir.string(), "particles");
  const std::string path = writer.write(p.frame(0.25));
  EXPECT_EQ(path, (dir / "particles/particles_000000.vtu").string());

  const std::string text = slurp(path);
  EXPECT_NE(text.find("format=\"appended\""), std::string::npos);
  EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);

  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), 500);
  EXPECT_EQ(g->GetNumberOfCells(), 500);
  EXPECT_EQ(g->GetCellType(7), VTK_VERTEX);
  vtkPointData* pd = g->GetPointData();
  vtkDataArray* velocity = array_of(pd, "velocity");
  vtkDataArray* drag = array_of(pd, "drag_force");
  for (vtkIdType i = 0; i < 500; ++i) {
    double xyz[3];
    g->GetPoint(i, xyz);
    EXPECT_EQ(xyz[0], static_cast<float>(p.x[i]));
    EXPECT_EQ(xyz[1], static_cast<float>(p.y[i]));
    EXPECT_EQ(xyz[2], 0.0);
    EXPECT_EQ(velocity->GetComponent(i, 0), static_cast<float>(p.vx[i]));
    EXPECT_EQ(velocity->GetComponent(i, 1), static_cast<float>(p.vy[i]));
    EXPECT_EQ(array_of(pd, "angular_velocity")->GetComponent(i, 0), static_cast<float>(p.omega[i]));
    EXPECT_EQ(array_of(pd, "local_porosity")->GetComponent(i, 0), static_cast<float>(p.eps[i]));
    EXPECT_EQ(drag->GetComponent(i, 1), static_cast<float>(p.fy[i]));
    EXPECT_EQ(array_of(pd, "id")->GetComponent(i, 0), p.id[i]);
    EXPECT_EQ(array_of(pd, "contacts")->GetComponent(i, 0), p.contacts[i]);
    EXPECT_EQ(array_of(pd, "diameter")->GetComponent(i, 0), static_cast<float>(1.545e-3));
  }
  EXPECT_EQ(array_of(g->GetFieldData(), "TimeValue")->GetComponent(0, 0), 0.25);
}

TEST(SeriesWriter, SpheresAreWrittenAtTheirPlaceAcrossTheGap) {
  const fs::path dir = bubblebed::render::test::fresh_dir("series_spheres");
  const Particles p(200);
  std::vector<double> z(200), vz(200);
  for (std::size_t i = 0; i < z.size(); ++i) {
    z[i] = 0.008 * (i + 0.5) / 200.0;
    vz[i] = 0.01 * (static_cast<double>(i % 11) - 5.0);
  }
  ParticleFrame f = p.frame(0.5);
  f.z = z.data();
  f.vz = vz.data();
  SeriesWriter writer(dir.string(), "particles");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(writer.write(f).c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), 200);
  vtkDataArray* velocity = array_of(g->GetPointData(), "velocity");
  for (vtkIdType i = 0; i < 200; ++i) {
    double xyz[3];
    g->GetPoint(i, xyz);
    EXPECT_EQ(xyz[0], static_cast<float>(p.x[i]));
    EXPECT_EQ(xyz[2], static_cast<float>(z[i]));
    EXPECT_EQ(velocity->GetComponent(i, 1), static_cast<float>(p.vy[i]));
    EXPECT_EQ(velocity->GetComponent(i, 2), static_cast<float>(vz[i]));
  }
}

TEST(SeriesWriter, OnlySelectedParticleFieldsAreWritten) {
  const fs::path dir = bubblebed::render::test::fresh_dir("series_selected");
  const Particles p(10);
  ParticleFrame f{0.1, 10, 1e-3, 0.09, 0.5, p.x.data(), p.y.data()};
  SeriesWriter writer(dir.string(), "particles");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(writer.write(f).c_str());
  reader->Update();
  vtkPointData* pd = reader->GetOutput()->GetPointData();
  EXPECT_EQ(pd->GetNumberOfArrays(), 1);  // the diameter only
  EXPECT_EQ(pd->GetArray("velocity"), nullptr);
}

TEST(SeriesWriter, FieldsReadBackByVtkEqualToFloatPrecision) {
  const fs::path dir = bubblebed::render::test::fresh_dir("series_fields");
  const Fields fl;
  SeriesWriter writer(dir.string(), "fields");
  const std::string path = writer.write(fl.frame(0.5));
  EXPECT_EQ(fs::path(path).extension(), ".vti");

  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 21);
  EXPECT_EQ(dims[1], 109);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[0], 0.09 / 20);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[1], 0.5 / 108);
  vtkCellData* cd = image->GetCellData();
  EXPECT_EQ(cd->GetArray("beta"), nullptr);  // not given, not written
  vtkDataArray* bubble = array_of(cd, "bubble");
  for (int k = 0; k < 20 * 108; ++k) {
    EXPECT_EQ(array_of(cd, "porosity")->GetComponent(k, 0), static_cast<float>(fl.eps[k]));
    EXPECT_EQ(array_of(cd, "pressure")->GetComponent(k, 0), static_cast<float>(fl.p[k]));
    EXPECT_EQ(array_of(cd, "gas_velocity")->GetComponent(k, 0), static_cast<float>(fl.u[k]));
    EXPECT_EQ(array_of(cd, "gas_velocity")->GetComponent(k, 1), static_cast<float>(fl.v[k]));
    EXPECT_EQ(bubble->GetComponent(k, 0), fl.eps[k] > 0.8 ? 1.0 : 0.0);
  }
  // VTK numbers cell (i, j) as i + nx j, the FieldFrame order.
  int ijk[3] = {3, 7, 0};
  EXPECT_EQ(image->ComputeCellId(ijk), 3 + 20 * 7);
}

TEST(SeriesWriter, LoadersGiveBackTheFrames) {
  const fs::path dir = bubblebed::render::test::fresh_dir("series_load");
  const Particles p(50);
  const Fields fl;
  SeriesWriter particles(dir.string(), "particles"), fields(dir.string(), "fields");
  const ParticleData d = load_particles(particles.write(p.frame(0.75)));
  EXPECT_EQ(d.time, 0.75);
  EXPECT_EQ(d.width, 0.09);
  EXPECT_EQ(d.height, 0.5);
  EXPECT_EQ(d.diameter, static_cast<float>(1.545e-3));
  ASSERT_EQ(d.x.size(), 50u);
  EXPECT_EQ(d.vy[9], static_cast<float>(p.vy[9]));
  EXPECT_EQ(d.id[9], p.id[9]);
  const FieldData f = load_fields(fields.write(fl.frame(0.75)));
  EXPECT_EQ(f.nx, 20);
  EXPECT_EQ(f.ny, 108);
  EXPECT_EQ(f.pressure[100], static_cast<float>(fl.p[100]));
  EXPECT_TRUE(f.beta.empty());
  EXPECT_EQ(f.frame().beta, nullptr);
}

TEST(SeriesWriter, PvdListsEveryOutputWithItsTime) {
  const fs::path dir = bubblebed::render::test::fresh_dir("series_pvd");
  const Particles p(20);
  SeriesWriter writer(dir.string(), "particles");
  for (int k = 1; k <= 5; ++k) writer.write(p.frame(0.01 * k));
  const auto entries = parse_pvd(writer.pvd_path());
  ASSERT_EQ(entries.size(), 5u);
  EXPECT_EQ(entries[2].time, 0.03);
  EXPECT_EQ(entries[2].file, "particles/particles_000002.vtu");  // relative
  expect_valid_collection(dir, "particles");
  EXPECT_FALSE(fs::exists(writer.pvd_path() + ".tmp"));
  EXPECT_THROW(writer.write(p.frame(0.05)), std::invalid_argument);  // time must increase
}

TEST(SeriesWriter, ResumeKeepsEarlierEntriesAndContinues) {
  const fs::path dir = bubblebed::render::test::fresh_dir("series_resume");
  const Particles p(20);
  {
    SeriesWriter writer(dir.string(), "particles");
    for (int k = 1; k <= 5; ++k) writer.write(p.frame(0.01 * k));
  }
  // Restart from a checkpoint at t = 0.03 s: outputs at 0.03 and later are redone.
  SeriesWriter resumed = SeriesWriter::resume(dir.string(), "particles", 0.03);
  ASSERT_EQ(resumed.entries().size(), 2u);
  resumed.write(p.frame(0.03));
  resumed.write(p.frame(0.04));
  const auto entries = parse_pvd(resumed.pvd_path());
  ASSERT_EQ(entries.size(), 4u);
  EXPECT_EQ(entries[2].time, 0.03);
  EXPECT_EQ(entries[3].file, "particles/particles_000003.vtu");
  expect_valid_collection(dir, "particles");
  // A missing .pvd resumes as an empty collection.
  EXPECT_TRUE(SeriesWriter::resume(dir.string(), "other").entries().empty());
}
