// render/panel_parts.cpp: camera, walls, colour bar and time label.
#include "render/panel_parts.hpp"

#include "render/text_style.hpp"

#include <cstdio>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace bubblebed::render {

namespace {

void set_camera(vtkRenderer* renderer, const PanelLayout& p) {
  // The world point at the centre of the panel's strip.
  const double cx = (p.x0 + 0.5 * p.width - p.bed_x) / p.pixels_per_metre;
  const double cy = (0.5 * p.height - p.bed_y) / p.pixels_per_metre;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(cx, cy, 0.0);
  camera->SetPosition(cx, cy, 1.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  // Half the strip's height in metres.
  camera->SetParallelScale(0.5 * p.height / p.pixels_per_metre);
  camera->SetClippingRange(0.5, 1.5);
}

void add_quad(vtkPoints* points, vtkCellArray* polys, double x0, double y0, double x1,
              double y1) {
  const vtkIdType base = points->GetNumberOfPoints();
  points->InsertNextPoint(x0, y0, 0.0);
  points->InsertNextPoint(x1, y0, 0.0);
  points->InsertNextPoint(x1, y1, 0.0);
  points->InsertNextPoint(x0, y1, 0.0);
  const vtkIdType ids[4] = {base, base + 1, base + 2, base + 3};
  polys->InsertNextCell(4, ids);
}

}  // namespace

vtkSmartPointer<vtkRenderer> make_panel_renderer(const PanelLayout& p, int image_width) {
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetViewport(static_cast<double>(p.x0) / image_width, 0.0,
                        static_cast<double>(p.x0 + p.width) / image_width, 1.0);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AutomaticLightCreationOff();
  set_camera(renderer, p);
  return renderer;
}

void add_walls(vtkRenderer* renderer, const PanelLayout& p, double thickness_px) {
  const double t = thickness_px / p.pixels_per_metre;
  const double w = p.bed_width_px / p.pixels_per_metre;
  const double h = p.bed_height_px / p.pixels_per_metre;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  add_quad(points, polys, -t, -t, 0.0, h);     // left wall
  add_quad(points, polys, w, -t, w + t, h);    // right wall
  add_quad(points, polys, -t, -t, w + t, 0.0); // floor
  vtkNew<vtkPolyData> walls;
  walls->SetPoints(points);
  walls->SetPolys(polys);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(walls);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.15, 0.15, 0.15);
  actor->GetProperty()->LightingOff();
  renderer->AddActor(actor);
}

vtkSmartPointer<vtkScalarBarActor> add_colour_bar(vtkRenderer* renderer, const PanelLayout& p,
                                                  vtkScalarsToColors* table,
                                                  const std::string& title) {
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(table);
  bar->SetTitle(title.c_str());
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%.2g");
  bar->SetOrientationToVertical();
  bar->UnconstrainedFontSizeOn();
  bar->SetBarRatio(0.22);
  bar->SetMaximumWidthInPixels(static_cast<int>(p.bar_width));
  style_text(bar->GetTitleTextProperty(), 16);
  style_text(bar->GetLabelTextProperty(), 15);
  bar->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  bar->GetPositionCoordinate()->SetValue(p.bar_x - p.x0, p.bar_y);
  bar->GetPosition2Coordinate()->SetCoordinateSystemToViewport();
  bar->GetPosition2Coordinate()->SetValue(p.bar_width, p.bar_height);
  renderer->AddActor2D(bar);
  return bar;
}

vtkSmartPointer<vtkRenderer> make_label_renderer(const PanelLayout& p, vtkTextActor* label) {
  style_text(label->GetTextProperty(), 22);
  label->GetTextProperty()->SetJustificationToCentered();
  label->GetTextProperty()->SetVerticalJustificationToCentered();
  label->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  label->SetPosition(p.label_x, p.label_y);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetLayer(1);
  renderer->PreserveColorBufferOn();
  renderer->InteractiveOff();
  renderer->AddActor2D(label);
  return renderer;
}

std::string time_text(double time) {
  char text[64];
  std::snprintf(text, sizeof text, "t = %.3f s", time);
  return text;
}

}  // namespace bubblebed::render
