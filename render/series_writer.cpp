// render/series_writer.cpp: XML writers, temporary names, atomic .pvd.
#include "render/series_writer.hpp"

#include <sstream>

#include "solver/util/durable_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "render/series_reader.hpp"

namespace bubblebed::render {

namespace fs = std::filesystem;

namespace {

// The number in ".../NAME_000012.vtu", or -1.
long file_index(const std::string& file) {
  const auto underscore = file.find_last_of('_');
  const auto dot = file.find_last_of('.');
  if (underscore == std::string::npos || dot == std::string::npos || dot < underscore) return -1;
  try {
    return std::stol(file.substr(underscore + 1, dot - underscore - 1));
  } catch (const std::exception&) {
    return -1;
  }
}

void configure(vtkXMLWriter* w, const std::string& path, int level) {
  w->SetFileName(path.c_str());
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToZLib();
  w->SetCompressionLevel(level);
  w->SetHeaderTypeToUInt64();
}

// Writes `data` to `tmp` with the writer its type needs; false on failure.
bool write_xml(vtkDataObject* data, const std::string& tmp, int level) {
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(data)) {
    vtkNew<vtkXMLUnstructuredGridWriter> w;
    configure(w, tmp, level);
    w->SetInputData(grid);
    return w->Write() == 1;
  }
  if (auto* image = vtkImageData::SafeDownCast(data)) {
    vtkNew<vtkXMLImageDataWriter> w;
    configure(w, tmp, level);
    w->SetInputData(image);
    return w->Write() == 1;
  }
  throw std::invalid_argument("SeriesWriter: only vtkUnstructuredGrid and vtkImageData");
}

const char* extension(vtkDataObject* data) {
  return vtkImageData::SafeDownCast(data) ? ".vti" : ".vtu";
}

}  // namespace

SeriesWriter::SeriesWriter(const std::string& dir, const std::string& name)
    : dir_(dir), name_(name) {
  if (name.empty() || name.find('/') != std::string::npos)
    throw std::invalid_argument("SeriesWriter: bad series name '" + name + "'");
  fs::create_directories(fs::path(dir_) / name_);
}

SeriesWriter SeriesWriter::resume(const std::string& dir, const std::string& name,
                                  double from_time) {
  SeriesWriter w(dir, name);
  if (!fs::exists(w.pvd_path())) return w;
  for (const SeriesEntry& e : read_pvd(w.pvd_path())) {
    if (!(e.time < from_time) || !fs::exists(fs::path(dir) / e.file)) continue;
    w.entries_.push_back(e);
    w.next_index_ = std::max(w.next_index_, file_index(e.file) + 1);
  }
  return w;
}

std::string SeriesWriter::pvd_path() const { return (fs::path(dir_) / (name_ + ".pvd")).string(); }

std::string SeriesWriter::write(const ParticleFrame& frame) {
  return write(frame.time, particles_to_vtk(frame));
}

std::string SeriesWriter::write(const FieldFrame& frame, const FieldExport& options) {
  return write(frame.time, fields_to_vtk(frame, options));
}

std::string SeriesWriter::write(double time, vtkDataObject* data) {
  if (!entries_.empty() && !(time > entries_.back().time))
    throw std::invalid_argument("SeriesWriter: time " + std::to_string(time) +
                                " s is not after the last output of " + name_);
  char number[32];
  std::snprintf(number, sizeof number, "_%06ld", next_index_);
  const std::string file = name_ + "/" + name_ + number + extension(data);
  const fs::path path = fs::path(dir_) / file;
  const std::string tmp = path.string() + ".tmp";
  if (!write_xml(data, tmp, level_)) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw FileWriteError("cannot write series file " + tmp +
                         " (VTK's writer failed: a full disk or an unwritable directory?)");
  }
  fs::rename(tmp, path);
  entries_.push_back({time, file});
  ++next_index_;
  write_pvd();
  return path.string();
}

// Durably (util/durable_file.hpp): a failed write leaves the last .pvd.
void SeriesWriter::write_pvd() const {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
  char line[64];
  for (const SeriesEntry& e : entries_) {
    std::snprintf(line, sizeof line, "%.17g", e.time);
    out << "    <DataSet timestep=\"" << line << "\" group=\"\" part=\"0\" file=\"" << e.file
        << "\"/>\n";
  }
  out << "  </Collection>\n</VTKFile>\n";
  write_file_durably(pvd_path(), out.str(), "series");
}

}  // namespace bubblebed::render
