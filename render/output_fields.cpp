// render/output_fields.cpp: selection by name, frame() and owning().
#include "render/output_fields.hpp"

#include <algorithm>

#include "solver/util/name_table.hpp"

namespace bubblebed::render {
namespace {

std::vector<std::string> valid_names() {
  std::vector<std::string> names;
  for (const ParticleArray& a : kParticleArrays) names.push_back(a.option);
  names.push_back(kContactsField);
  for (const FieldArray& a : kFieldArrays) names.push_back(a.option);
  names.push_back(kBubbleField);
  return names;
}

const double* or_null(const std::vector<double>& v) { return v.empty() ? nullptr : v.data(); }
const int* or_null(const std::vector<int>& v) { return v.empty() ? nullptr : v.data(); }

template <class T>
std::vector<T> copy_of(const T* v, std::size_t n) {
  return v ? std::vector<T>(v, v + n) : std::vector<T>();
}

// The table's arrays: view -> data (owning) or data -> view (frame).
template <class Array, std::size_t N, class Frame, class Data>
void own_arrays(const Array (&arrays)[N], const Frame& f, std::size_t n, Data& d) {
  for (const Array& a : arrays) {
    d.*a.data_x = copy_of(f.*a.x, n);
    if (a.y) d.*a.data_y = copy_of(f.*a.y, n);
  }
}
template <class Array, std::size_t N, class Frame, class Data>
void view_arrays(const Array (&arrays)[N], const Data& d, Frame& f) {
  for (const Array& a : arrays) {
    f.*a.x = or_null(d.*a.data_x);
    if (a.y) f.*a.y = or_null(d.*a.data_y);
  }
}

// The bed and the grid a frame describes, copied between a view and its
// owning data (either way).
template <class From, class To>
void copy_bed(const From& from, To& to) {
  to.time = from.time;
  to.diameter = from.diameter;
  to.width = from.width;
  to.height = from.height;
}
template <class From, class To>
void copy_grid(const From& from, To& to) {
  to.time = from.time;
  to.nx = from.nx;
  to.ny = from.ny;
  to.dx = from.dx;
  to.dy = from.dy;
}

}  // namespace

OutputSelection OutputSelection::parse(const std::string& option, const std::string& list) {
  OutputSelection s;
  const std::vector<std::string> valid = valid_names();
  for (const std::string& w : split_list(list)) {
    if (w == "all") {
      s.all_ = true;
      continue;
    }
    if (std::find(valid.begin(), valid.end(), w) == valid.end())
      throw UnknownNameError(option + " = \"" + list + "\": \"" + w + "\" is not one of " +
                             output_field_names());
    s.names_.push_back(w);
  }
  if (!s.all_ && s.names_.empty())
    throw UnknownNameError(option + " is empty: must list some of " + output_field_names());
  return s;
}

bool OutputSelection::has(const std::string& name) const {
  return all_ || std::find(names_.begin(), names_.end(), name) != names_.end();
}

bool OutputSelection::any_grid_field() const {
  for (const FieldArray& a : kFieldArrays)
    if (has(a.option)) return true;
  return has(kBubbleField);
}

std::string output_field_names() {
  std::string s = "all";
  for (const std::string& n : valid_names()) s += ", " + n;
  return s;
}

ParticleFrame ParticleData::frame() const {
  ParticleFrame f;
  copy_bed(*this, f);
  f.n = x.size();
  f.x = or_null(x);
  f.y = or_null(y);
  f.z = or_null(z);
  f.vz = or_null(vz);
  view_arrays(kParticleArrays, *this, f);
  f.id = or_null(id);
  f.contacts = or_null(contacts);
  return f;
}

FieldFrame FieldData::frame() const {
  FieldFrame f;
  copy_grid(*this, f);
  view_arrays(kFieldArrays, *this, f);
  return f;
}

ParticleData owning(const ParticleFrame& f) {
  ParticleData d;
  copy_bed(f, d);
  d.x = copy_of(f.x, f.n);
  d.y = copy_of(f.y, f.n);
  d.z = copy_of(f.z, f.n);
  d.vz = copy_of(f.vz, f.n);
  own_arrays(kParticleArrays, f, f.n, d);
  d.id = copy_of(f.id, f.n);
  d.contacts = copy_of(f.contacts, f.n);
  return d;
}

FieldData owning(const FieldFrame& f) {
  FieldData d;
  copy_grid(f, d);
  own_arrays(kFieldArrays, f, static_cast<std::size_t>(f.nx) * f.ny, d);
  return d;
}

}  // namespace bubblebed::render
