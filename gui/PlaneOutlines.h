#pragma once
// The MPR planes' positions in the 3D view: each view's field of view as a rectangle in its
// colour, drawn with the heart (HWRC composites it by the opaque depth). A panel toggle.
#include <vtkSmartPointer.h>

#include <memory>
#include <string>
#include <vector>

class vtkActor;
class vtkPoints;
class vtkRenderer;

namespace cardio {

class MprView;

class PlaneOutlines {
 public:
  PlaneOutlines(vtkRenderer* renderer, const std::vector<std::unique_ptr<MprView>>& views);
  ~PlaneOutlines();
  PlaneOutlines(const PlaneOutlines&) = delete;
  PlaneOutlines& operator=(const PlaneOutlines&) = delete;

  void setVisible(bool visible);
  bool visible() const { return visible_; }
  // Moves each rectangle to its view's plane (call after the views were updated).
  void update();

 private:
  vtkRenderer* renderer_;
  const std::vector<std::unique_ptr<MprView>>& views_;
  std::vector<vtkSmartPointer<vtkPoints>> points_;
  std::vector<vtkSmartPointer<vtkActor>> actors_;
  bool visible_ = true;
};

}  // namespace cardio
