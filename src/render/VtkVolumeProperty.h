#pragma once
// Our transfer function as a vtkVolumeProperty, so vtkGPUVolumeRayCastMapper and
// vtkFixedPointVolumeRayCastMapper (and the viewer's VTK views) show the same optics: the same
// piecewise-linear colour and opacity nodes, opacity per tf.unitDistanceMm() (VTK's scalar
// opacity unit distance has the same meaning), linear interpolation, no shading.
#include <vtkSmartPointer.h>

#include "core/raycast/TransferFunction.h"

class vtkVolumeProperty;

namespace cardio {

vtkSmartPointer<vtkVolumeProperty> makeVolumeProperty(const TransferFunction& tf);

}  // namespace cardio
