// render/output_fields.hpp: the one table of what the ParaView series hold.
//
// Each array: the name output_fields selects it by, its VTK array name and
// unit, and where it lives in a frame (a view, frames.hpp) and in the
// owning data (frame_data.hpp): x alone for a scalar, x and y for a vector
// (written with z = 0). The writer (vtk_data.cpp), the reader
// (series_reader.cpp), frame() and owning() all go through these tables.
// Besides them: positions, id and diameter (always written), `contacts`
// (an integer count) and `bubble` (the 0/1 mask eps_g > bubble_porosity,
// made from the porosity). "all" selects every field.
#pragma once

#include <string>
#include <vector>

#include "render/frame_data.hpp"

namespace bubblebed::render {

template <class Frame, class Data>
struct SeriesArray {
  const char* option;  // the name in output_fields
  const char* vtk;     // the array name in the .vtu/.vti files
  const char* unit;
  const double* Frame::*x;
  const double* Frame::*y;  // nullptr: a scalar
  std::vector<double> Data::*data_x;
  std::vector<double> Data::*data_y;
};
using ParticleArray = SeriesArray<ParticleFrame, ParticleData>;
using FieldArray = SeriesArray<FieldFrame, FieldData>;

inline const ParticleArray kParticleArrays[] = {
    {"velocity", "velocity", "m/s", &ParticleFrame::vx, &ParticleFrame::vy, &ParticleData::vx,
     &ParticleData::vy},
    {"angular_velocity", "angular_velocity", "rad/s", &ParticleFrame::omega, nullptr,
     &ParticleData::omega, nullptr},
    {"local_porosity", "local_porosity", "-", &ParticleFrame::local_porosity, nullptr,
     &ParticleData::local_porosity, nullptr},
    {"drag", "drag_force", "N", &ParticleFrame::drag_x, &ParticleFrame::drag_y,
     &ParticleData::drag_x, &ParticleData::drag_y},
};
inline const FieldArray kFieldArrays[] = {
    {"porosity", "porosity", "-", &FieldFrame::porosity, nullptr, &FieldData::porosity, nullptr},
    {"solids_fraction", "solids_fraction", "-", &FieldFrame::solids_fraction, nullptr,
     &FieldData::solids_fraction, nullptr},
    {"gas_velocity", "gas_velocity", "m/s", &FieldFrame::gas_u, &FieldFrame::gas_v,
     &FieldData::gas_u, &FieldData::gas_v},
    {"pressure", "pressure", "Pa", &FieldFrame::pressure, nullptr, &FieldData::pressure, nullptr},
    {"beta", "beta", "kg/(m3 s)", &FieldFrame::beta, nullptr, &FieldData::beta, nullptr},
    {"particle_velocity", "particle_velocity", "m/s", &FieldFrame::particle_u,
     &FieldFrame::particle_v, &FieldData::particle_u, &FieldData::particle_v},
};
inline constexpr const char* kContactsField = "contacts";  // particles, integer
inline constexpr const char* kBubbleField = "bubble";      // grid, from the porosity

// The fields output_fields selected.
class OutputSelection {
 public:
  // "all" or a comma-separated list of the names above; throws
  // UnknownNameError (solver/util/name_table.hpp) naming `option` and
  // listing the valid names on an unknown or an empty list.
  static OutputSelection parse(const std::string& option, const std::string& list);
  bool has(const std::string& name) const;
  bool any_grid_field() const;  // one of kFieldArrays or bubble

 private:
  std::vector<std::string> names_;
  bool all_ = false;
};

// Every name output_fields accepts, "all" first: "all, velocity, ...".
std::string output_field_names();

}  // namespace bubblebed::render
