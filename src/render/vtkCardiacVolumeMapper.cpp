#include "render/vtkCardiacVolumeMapper.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "render/RaycastGeometry.h"
#include "render/RaycastUniforms.h"
#include "render/RenderTarget.h"

vtkCardiacVolumeMapper::vtkCardiacVolumeMapper() { this->TransferFunctionTime.Modified(); }

vtkCardiacVolumeMapper::~vtkCardiacVolumeMapper() = default;

void vtkCardiacVolumeMapper::SetTransferFunction(const cardio::TransferFunction& tf) {
  this->TransferFunction = tf;
  this->TransferFunctionTime.Modified();
  this->Modified();
}

void vtkCardiacVolumeMapper::Fail(const std::string& message) {
  if (message != this->LastError) vtkErrorMacro(<< message);
  this->LastError = message;
}

vtkImageData* vtkCardiacVolumeMapper::Int16Input(const std::string& mapperName) {
  if (this->GetInputAlgorithm()) this->GetInputAlgorithm()->Update();
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetDataSetInput());
  if (!image) {
    this->Fail(mapperName + ": no vtkImageData input");
    return nullptr;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars || scalars->GetDataType() != VTK_SHORT || scalars->GetNumberOfComponents() != 1) {
    this->Fail(mapperName + ": the input must hold one VTK_SHORT (int16 HU) component per voxel");
    return nullptr;
  }
  return image;
}

void vtkCardiacVolumeMapper::Render(vtkRenderer* renderer, vtkVolume* volume) {
  this->BeginFrame();
  vtkOpenGLRenderWindow* window = nullptr;
  const std::string problem = cardio::prepareRenderTarget(renderer, this->MapperName(), window);
  if (!problem.empty()) {
    this->Fail(problem);
    return;
  }
  vtkImageData* image = this->ValidatedInput();
  if (!image || !this->ValidateCuts()) return;
  if (!this->PrepareResources(window, image)) return;
  this->Draw(renderer, volume, image);
  this->LastError.clear();
}

bool vtkCardiacVolumeMapper::ValidateCuts() {
  const int planes = this->ClippingPlanes ? this->ClippingPlanes->GetNumberOfItems() : 0;
  if (planes > cardio::RaycastUniforms::kMaxClippingPlanes) {
    this->Fail(std::string(this->MapperName()) + ": " + std::to_string(planes) +
               " clipping planes given, at most " +
               std::to_string(cardio::RaycastUniforms::kMaxClippingPlanes) + " are supported");
    return false;
  }
  this->FrameCropping.reset();
  if (!this->Cropping) return true;
  std::array<double, 6> regionPlanes;
  std::copy(this->CroppingRegionPlanes, this->CroppingRegionPlanes + 6, regionPlanes.begin());
  try {
    this->FrameCropping.emplace(regionPlanes, this->CroppingRegionFlags);
  } catch (const std::invalid_argument& e) {
    this->Fail(std::string(this->MapperName()) + ": " + e.what());
    return false;
  }
  return this->SupportsCropping(*this->FrameCropping);
}

double* vtkCardiacVolumeMapper::GetBounds() {
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetDataSetInput());
  if (!image) {
    vtkMath::UninitializeBounds(this->Bounds);
    return this->Bounds;
  }
  if (this->GetInputAlgorithm()) this->GetInputAlgorithm()->Update();
  cardio::RaycastGeometry::dataBounds(image, this->Bounds);
  return this->Bounds;
}

void vtkCardiacVolumeMapper::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TransferFunction revision: " << this->TransferFunction.revision() << "\n"
     << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}
