// render/particle_panel.hpp: particles as discs of their true diameter.
//
// One vtkPointGaussianMapper draws every particle as a splat whose
// fragment shader keeps the unit disc (radius = d/2 in world units), so a
// frame is one draw call of n small triangles; colours come from a fixed
// viridis table of the speed |v| [m/s] or the local porosity [-]; the
// panel's title says which. The sphere mode's spheres (a frame with z) are
// drawn as the camera in front of the front plate sees them: a sphere nearer
// the front covers those behind it.
#pragma once

#include <string>

#include <vtkSmartPointer.h>

#include "render/frames.hpp"
#include "render/layout.hpp"
#include "solver/util/name_table.hpp"

class vtkFloatArray;
class vtkPointGaussianMapper;
class vtkPoints;
class vtkPolyData;
class vtkRenderer;

namespace bubblebed::render {

enum class ParticleColour { speed, local_porosity };
// The particle colourings by name (frame_colour).
inline constexpr Named<ParticleColour> kParticleColours[] = {
    {"speed", ParticleColour::speed}, {"local_porosity", ParticleColour::local_porosity}};

struct ParticleStyle {
  ParticleColour colour_by = ParticleColour::speed;
  double speed_min = 0.0, speed_max = 1.0;        // colour range [m/s]
  double porosity_min = 0.4, porosity_max = 1.0;  // colour range [-]
};

// The panel's title: "particles,\ncoloured by speed [m/s]" (two lines: it
// fits over a narrow bed and its colour bar).
std::string particle_title(ParticleColour colour_by);

class ParticlePanel {
 public:
  ParticlePanel(vtkRenderer* renderer, const PanelLayout& layout, const ParticleStyle& style);
  // Copies positions and the colour quantity of `frame`.
  void update(const ParticleFrame& frame);

 private:
  ParticleStyle style_;
  double pixels_per_metre_;
  double view_height_;  // [m]
  vtkSmartPointer<vtkPoints> points_;
  vtkSmartPointer<vtkFloatArray> values_;
  vtkSmartPointer<vtkPolyData> data_;
  vtkPointGaussianMapper* mapper_ = nullptr;
};

}  // namespace bubblebed::render
