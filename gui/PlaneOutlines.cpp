#include "PlaneOutlines.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "MprView.h"

namespace cardio {

PlaneOutlines::PlaneOutlines(vtkRenderer* renderer,
                             const std::vector<std::unique_ptr<MprView>>& views)
    : renderer_(renderer), views_(views) {
  for (const auto& view : views_) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetNumberOfPoints(4);
    vtkNew<vtkCellArray> lines;
    const vtkIdType loop[5] = {0, 1, 2, 3, 0};
    lines->InsertNextCell(5, loop);
    vtkNew<vtkPolyData> outline;
    outline->SetPoints(points);
    outline->SetLines(lines);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(outline);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    const ImU32 c = view->colour();
    actor->GetProperty()->SetColor((c & 0xff) / 255.0, ((c >> 8) & 0xff) / 255.0,
                                   ((c >> 16) & 0xff) / 255.0);
    actor->GetProperty()->SetLineWidth(2);
    actor->GetProperty()->LightingOff();
    actor->PickableOff();
    renderer_->AddActor(actor);
    points_.push_back(points);
    actors_.push_back(actor);
  }
}

PlaneOutlines::~PlaneOutlines() {
  for (const auto& actor : actors_) renderer_->RemoveActor(actor);
}

void PlaneOutlines::setVisible(bool visible) {
  visible_ = visible;
  for (const auto& actor : actors_) actor->SetVisibility(visible ? 1 : 0);
}

void PlaneOutlines::update() {
  for (std::size_t i = 0; i < views_.size(); ++i) {
    const ReslicePlane& p = views_[i]->plane();
    const double x1 = p.width() - 0.5, y1 = p.height() - 0.5;
    const Vec3 corners[4] = {p.pixelCentre(-0.5, -0.5), p.pixelCentre(x1, -0.5),
                             p.pixelCentre(x1, y1), p.pixelCentre(-0.5, y1)};
    bool moved = false;
    for (int k = 0; k < 4; ++k) {
      double old[3];
      points_[i]->GetPoint(k, old);
      moved =
          moved || old[0] != corners[k][0] || old[1] != corners[k][1] || old[2] != corners[k][2];
      points_[i]->SetPoint(k, corners[k].data());
    }
    if (moved) points_[i]->Modified();
  }
}

}  // namespace cardio
