// render/vtk_data.hpp: solver state -> VTK data sets, for files and ParaView.
//
// Particles become a vtkUnstructuredGrid of vertex cells at (x, y, z) with
// point data (z = 0 and the velocity's third component 0 for discs); fields a vtkImageData of nx x ny cells (origin 0, spacing
// dx, dy) with cell data. Only the fields given (non-null) are copied.
// Values are stored as 32-bit floats (ids and counts as 32-bit ints):
// float precision is what the series promise.
//
// Field data: TimeValue [s] (ParaView shows it) and, for particles,
// bed_size = (width, height) [m].
// Array names and units:
//   particles: id [-], diameter [m], velocity [m/s] (3 components),
//     angular_velocity [rad/s], local_porosity [-], drag_force [N] (3),
//     contacts [-]
//   fields: porosity [-], solids_fraction [-], gas_velocity [m/s] (3),
//     pressure [Pa], beta [kg/(m3 s)], particle_velocity [m/s] (3),
//     bubble [0/1] = porosity > bubble_threshold
#pragma once

#include <vtkSmartPointer.h>

#include "render/frames.hpp"

class vtkImageData;
class vtkUnstructuredGrid;

namespace bubblebed::render {

struct FieldExport {
  bool bubble_mask = true;        // needs the porosity
  double bubble_threshold = 0.8;  // eps_g above which a cell is bubble [-]
};

vtkSmartPointer<vtkUnstructuredGrid> particles_to_vtk(const ParticleFrame& frame);
vtkSmartPointer<vtkImageData> fields_to_vtk(const FieldFrame& frame, const FieldExport& options = {});

}  // namespace bubblebed::render
