#include "render/VtkVolumeProperty.h"

#include <cmath>

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

namespace cardio {

namespace {
// TransferFunction keeps its nodes private, so they are recovered as the breakpoints of its
// piecewise-linear curves on the integer HU grid of CT (exact for nodes at whole HU, as in every
// preset). Outside this range both VTK and TransferFunction hold the end values.
constexpr int kHuLow = -1024, kHuHigh = 3071;

template <typename Evaluate, typename Add>
void addBreakpoints(Evaluate value, Add add) {
  for (int hu = kHuLow; hu <= kHuHigh; ++hu) {
    const bool end = hu == kHuLow || hu == kHuHigh;
    if (end || !(std::abs(value(hu - 1) - 2 * value(hu) + value(hu + 1)) < 1e-9)) add(hu);
  }
}
}  // namespace

vtkSmartPointer<vtkVolumeProperty> makeVolumeProperty(const TransferFunction& tf) {
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  // A kink in any channel is a colour node.
  for (int ch = 0; ch < 3; ++ch)
    addBreakpoints([&](int hu) { return tf.color(hu)[ch]; },
                   [&](int hu) {
                     const Rgb c = tf.color(hu);
                     color->AddRGBPoint(hu, c[0], c[1], c[2]);
                   });
  addBreakpoints([&](int hu) { return tf.opacity(hu); },
                 [&](int hu) { opacity->AddPoint(hu, tf.opacity(hu)); });
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(tf.unitDistanceMm());
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

}  // namespace cardio
