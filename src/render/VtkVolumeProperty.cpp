#include "render/VtkVolumeProperty.h"

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

namespace cardio {

vtkSmartPointer<vtkVolumeProperty> makeVolumeProperty(const TransferFunction& tf) {
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  for (const auto& node : tf.colorNodes())
    color->AddRGBPoint(node.hu, node.value[0], node.value[1], node.value[2]);
  for (const auto& node : tf.opacityNodes()) opacity->AddPoint(node.hu, node.value[0]);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(tf.unitDistanceMm());
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

}  // namespace cardio
