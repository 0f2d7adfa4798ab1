#include "render/vtkTextureSlicerMapper.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtkVolume.h>
#include <vtk_glew.h>

#include <array>
#include <sstream>
#include <stdexcept>

#include "render/PremultipliedOver.h"
#include "render/RaycastDepthTexture.h"
#include "render/RaycastGeometry.h"
#include "render/RaycastTransferTables.h"
#include "render/RaycastUniforms.h"
#include "render/RaycastVolumeTexture.h"
#include "render/SlicerGeometry.h"
#include "render/SlicerProgram.h"

vtkStandardNewMacro(vtkTextureSlicerMapper);

vtkTextureSlicerMapper::vtkTextureSlicerMapper()
    : Program(std::make_unique<cardio::SlicerProgram>()),
      VolumeTexture(std::make_unique<cardio::RaycastVolumeTexture>()),
      Tables(std::make_unique<cardio::RaycastTransferTables>()),
      Depth(std::make_unique<cardio::RaycastDepthTexture>()) {}

vtkTextureSlicerMapper::~vtkTextureSlicerMapper() = default;

int vtkTextureSlicerMapper::GetVolumeUploadCount() const {
  return this->VolumeTexture->uploadCount();
}

vtkImageData* vtkTextureSlicerMapper::ValidatedInput() {
  vtkImageData* image = this->Int16Input("3DTM");
  if (!image) return nullptr;
  if (this->GetBlendMode() != COMPOSITE_BLEND) {
    this->Fail("3DTM: only the composite blend mode is implemented");
    return nullptr;
  }
  return image;
}

bool vtkTextureSlicerMapper::SupportsCropping(const cardio::CroppingRegions& cropping) {
  // A slice fragment adds the slab to the next slice: it has one interval per ray to cut it at.
  if (cropping.isBox()) return true;
  std::ostringstream flags;
  flags << std::hex << std::showbase << cropping.flags();
  this->Fail("3DTM: cropping region flags " + flags.str() +
             " keep regions that are not one box (fence, cross, ...); 3DTM crops to a box of "
             "regions only (e.g. the subvolume), HWRC draws every VTK region flag");
  return false;
}

bool vtkTextureSlicerMapper::PrepareResources(vtkOpenGLRenderWindow* window, vtkImageData* image) {
  const std::string problem = this->Program->prepare(window);
  if (!problem.empty()) {
    this->Fail(problem);
    return false;
  }
  try {
    this->VolumeTexture->update(window, image);
    if (this->TransferFunctionTime > this->TablesTime ||
        !this->Tables->preIntegrated()->GetHandle()) {
      this->Tables->update(window, this->TransferFunction);
      this->TablesTime.Modified();
    }
  } catch (const std::exception& e) {
    this->Fail(e.what());
    return false;
  }
  return true;
}

namespace {

// The 8 world corners of the index box [low, high], corner c taking high on axis a when bit a
// of c is set.
std::array<cardio::SlicerGeometry::Point, 8> worldCorners(const cardio::RaycastGeometry& geometry,
                                                          const double low[3],
                                                          const double high[3]) {
  const auto& m = geometry.indexToWorld();
  std::array<cardio::SlicerGeometry::Point, 8> corners;
  for (int c = 0; c < 8; ++c) {
    const double index[3] = {c & 1 ? high[0] : low[0], c & 2 ? high[1] : low[1],
                             c & 4 ? high[2] : low[2]};
    for (int r = 0; r < 3; ++r)
      corners[c][r] =
          m[4 * r] * index[0] + m[4 * r + 1] * index[1] + m[4 * r + 2] * index[2] + m[4 * r + 3];
  }
  return corners;
}

void setWorldToClip(vtkShaderProgram* program, vtkRenderer* renderer, double aspect) {
  vtkMatrix4x4* projection =
      renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  float columnMajor[16];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      columnMajor[4 * c + r] = static_cast<float>(projection->GetElement(r, c));
  program->SetUniformMatrix4x4("worldToClip", columnMajor);
}

}  // namespace

void vtkTextureSlicerMapper::Draw(vtkRenderer* renderer, vtkVolume* volume, vtkImageData* image) {
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  std::array<int, 4> viewport;
  renderer->GetTiledSizeAndOrigin(&viewport[2], &viewport[3], &viewport[0], &viewport[1]);
  if (viewport[2] < 1 || viewport[3] < 1) return;
  this->Depth->capture(window, viewport[0], viewport[1], viewport[2], viewport[3]);

  const cardio::RaycastGeometry geometry(image, volume);
  double low[3], high[3];
  geometry.box(low, high);
  vtkCamera* camera = renderer->GetActiveCamera();
  double view[3];
  camera->GetDirectionOfProjection(view);
  const double sliceMm = this->SliceStep * geometry.smallestSpacing();
  const auto corners = worldCorners(geometry, low, high);
  const double* eye = camera->GetPosition();
  const cardio::SlicerGeometry slices(corners, {eye[0], eye[1], eye[2]},
                                      {view[0], view[1], view[2]}, sliceMm);
  this->SliceCount = slices.planeCount();

  // Back to front, each slice over what is behind it; the CPU orders the slices, not the depth
  // test.
  const cardio::PremultipliedOver blending(window->GetState());

  vtkShaderProgram* program = this->Program->bind(window);
  vtkTextureObject* textures[4] = {this->VolumeTexture->texture(), this->Tables->preIntegrated(),
                                   this->Tables->classification(), this->Depth->texture()};
  for (vtkTextureObject* t : textures) t->Activate();
  cardio::RaycastUniforms uniforms(program);
  uniforms.setTextureUnits(textures[0]->GetTextureUnit(), textures[1]->GetTextureUnit(),
                           textures[2]->GetTextureUnit(), textures[3]->GetTextureUnit(),
                           textures[0]->GetTextureUnit());
  uniforms.setCamera(renderer, viewport, viewport);
  uniforms.setVolume(geometry, low, high, {1, 1, 1});
  uniforms.setClipping(this->GetClippingPlanes());
  uniforms.setCropping(this->FrameCropping, geometry.indexToData());
  setWorldToClip(program, renderer, static_cast<double>(viewport[2]) / viewport[3]);
  const double unitView[3] = {view[0], view[1], view[2]};  // vtkCamera keeps it unit length
  program->SetUniform3f("viewDirection", unitView);
  program->SetUniform3f("sliceOrigin", eye);
  program->SetUniformf("sliceDistanceMm", static_cast<float>(sliceMm));
  // Rays between two planes first (their box faces), then the slices farthest first.
  program->SetUniformi("boxFaces", 1);
  this->Program->draw(cardio::SlicerGeometry::boxFaces(corners));
  program->SetUniformi("boxFaces", 0);
  this->Program->draw(slices.triangles());

  for (vtkTextureObject* t : textures) t->Deactivate();
}

void vtkTextureSlicerMapper::ReleaseGraphicsResources(vtkWindow* window) {
  this->Program->release(window);
  this->VolumeTexture->release(window);
  this->Tables->release(window);
  this->Depth->release(window);
  this->TablesTime = vtkTimeStamp();
}

void vtkTextureSlicerMapper::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SliceStep: " << this->SliceStep << " voxels\n"
     << indent << "SliceCount: " << this->SliceCount << "\n"
     << indent << "VolumeUploadCount: " << this->GetVolumeUploadCount() << "\n"
     << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}
