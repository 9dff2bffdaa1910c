// render/particle_panel.cpp: point splats cut to discs, coloured by a table.
#include "render/particle_panel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include "render/colour_maps.hpp"
#include "render/panel_parts.hpp"

namespace bubblebed::render {

namespace {
// offsetVCVSOutput is the fragment's offset from the centre in units of
// the splat scale (the radius). Flat colour inside the unit disc; at the
// rim the colour is mixed with the white background by the pixel's covered
// fraction (a one-pixel ramp from the screen-space derivative), so discs of
// a few pixels stay round. No blending (the translucent pass costs 25 ms a
// frame in llvmpipe): rim fragments are pushed behind by their uncovered
// fraction, so a disc's core always wins over a neighbour's rim.
constexpr const char* kDiscShader =
    "//VTK::Color::Impl\n"
    "float r = length(offsetVCVSOutput.xy);\n"
    "float coverage = clamp((1.0 - r) / max(fwidth(r), 1e-6) + 0.5, 0.0, 1.0);\n"
    "if (coverage <= 0.0) { discard; }\n"
    "ambientColor = mix(vec3(1.0), ambientColor, coverage);\n"
    "diffuseColor = vec3(0.0);\n"
    "gl_FragDepth = gl_FragCoord.z + 0.01 * (1.0 - coverage);\n";
}  // namespace

ParticlePanel::ParticlePanel(vtkRenderer* renderer, const PanelLayout& layout,
                             const ParticleStyle& style)
    : style_(style),
      pixels_per_metre_(layout.pixels_per_metre),
      view_height_(layout.bed_height_px / layout.pixels_per_metre) {
  const bool by_speed = style.colour_by == ParticleColour::speed;
  const double lo = by_speed ? style.speed_min : style.porosity_min;
  const double hi = by_speed ? style.speed_max : style.porosity_max;
  auto table = viridis_table(lo, hi);

  points_ = vtkSmartPointer<vtkPoints>::New();
  points_->SetDataTypeToFloat();
  values_ = vtkSmartPointer<vtkFloatArray>::New();
  values_->SetName("colour");
  data_ = vtkSmartPointer<vtkPolyData>::New();
  data_->SetPoints(points_);
  data_->GetPointData()->SetScalars(values_);

  vtkNew<vtkPointGaussianMapper> mapper;
  mapper->SetInputData(data_);
  mapper->SetSplatShaderCode(kDiscShader);
  mapper->SetTriangleScale(1.0f);
  mapper->EmissiveOff();
  mapper->SetLookupTable(table);
  mapper->SetScalarRange(lo, hi);
  mapper->SetScalarModeToUsePointData();
  mapper->ScalarVisibilityOn();
  mapper_ = mapper;
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  renderer->AddActor(actor);

  add_walls(renderer, layout);
  add_colour_bar(renderer, layout, table, by_speed ? "speed [m/s]" : "local porosity [-]");
  add_panel_title(renderer, layout, particle_title(style.colour_by));
}

std::string particle_title(ParticleColour colour_by) {
  return colour_by == ParticleColour::speed ? "particles,\ncoloured by speed"
                                            : "particles, coloured\nby local porosity";
}

void ParticlePanel::update(const ParticleFrame& f) {
  const bool by_speed = style_.colour_by == ParticleColour::speed;
  if (!f.x || !f.y) throw std::invalid_argument("particle scene: positions are required");
  if (by_speed && (!f.vx || !f.vy))
    throw std::invalid_argument("particle scene: colour by speed needs vx, vy");
  if (!by_speed && !f.local_porosity)
    throw std::invalid_argument("particle scene: colour by local porosity needs local_porosity");
  // Particles wholly above the shown part of the bed are left out.
  const double top = view_height_ + 0.5 * f.diameter;
  vtkIdType count = 0;
  for (std::size_t i = 0; i < f.n; ++i) count += f.y[i] <= top;
  points_->SetNumberOfPoints(count);
  values_->SetNumberOfValues(count);
  float* xyz = static_cast<float*>(points_->GetVoidPointer(0));
  float* value = values_->GetPointer(0);
  vtkIdType shown = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    if (f.y[i] > top) continue;
    xyz[3 * shown + 0] = static_cast<float>(f.x[i]);
    xyz[3 * shown + 1] = static_cast<float>(f.y[i]);
    // the spheres nearer the front plate (larger z, the camera's side) drawn over those behind
    xyz[3 * shown + 2] = f.z ? static_cast<float>(f.z[i]) : 0.0f;
    const double speed = f.vz ? std::sqrt(f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i] + f.vz[i] * f.vz[i])
                              : std::hypot(f.vx[i], f.vy[i]);
    value[shown] = static_cast<float>(by_speed ? speed : f.local_porosity[i]);
    ++shown;
  }
  points_->Modified();
  values_->Modified();
  data_->Modified();
  // The splat triangle holds the disc plus the half-pixel rim ramp.
  const double radius_px = 0.5 * f.diameter * pixels_per_metre_;
  mapper_->SetScaleFactor(0.5 * f.diameter);
  mapper_->SetTriangleScale(static_cast<float>(1.0 + 1.0 / std::max(radius_px, 0.5)));
}

}  // namespace bubblebed::render
