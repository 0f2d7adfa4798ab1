#include "render/RaycastUniforms.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>

#include <stdexcept>
#include <string>

#include "core/raycast/EmptySpaceGrid.h"
#include "render/RaycastGeometry.h"
#include "render/RaycastTransferTables.h"

namespace cardio {

void RaycastUniforms::setMatrix(const char* name, const std::array<double, 16>& rowMajor) {
  float columnMajor[16];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) columnMajor[4 * c + r] = static_cast<float>(rowMajor[4 * r + c]);
  program_->SetUniformMatrix4x4(name, columnMajor);
}

void RaycastUniforms::setCamera(vtkRenderer* renderer, const std::array<int, 4>& viewport,
                                const std::array<int, 4>& pixels) {
  const double aspect = static_cast<double>(viewport[2]) / viewport[3];
  vtkMatrix4x4* projection =
      renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  std::array<double, 16> inverse;
  vtkMatrix4x4::Invert(*projection->Element, inverse.data());
  setMatrix("ndcToWorld", inverse);
  const float origin[2] = {static_cast<float>(pixels[0]), static_cast<float>(pixels[1])};
  const float size[2] = {static_cast<float>(pixels[2]), static_cast<float>(pixels[3])};
  program_->SetUniform2f("viewportOrigin", origin);
  program_->SetUniform2f("viewportSize", size);
}

void RaycastUniforms::setVolume(const RaycastGeometry& geometry, const double boxLow[3],
                                const double boxHigh[3], const std::array<int, 3>& blockCounts) {
  setMatrix("worldToIndex", geometry.worldToIndex());
  program_->SetUniform3f("boxLow", boxLow);
  program_->SetUniform3f("boxHigh", boxHigh);
  const double dims[3] = {static_cast<double>(geometry.dimensions()[0]),
                          static_cast<double>(geometry.dimensions()[1]),
                          static_cast<double>(geometry.dimensions()[2])};
  program_->SetUniform3f("volumeDimensions", dims);
  const double blocks[3] = {static_cast<double>(blockCounts[0]),
                            static_cast<double>(blockCounts[1]),
                            static_cast<double>(blockCounts[2])};
  program_->SetUniform3f("blockCount", blocks);
  program_->SetUniformf("blockSize", static_cast<float>(EmptySpaceGrid::kBlockSize));
  program_->SetUniformf("tableSize",
                        static_cast<float>(RaycastTransferTables::kPreIntegrationSize));
  program_->SetUniformf("classificationSize",
                        static_cast<float>(RaycastTransferTables::kClassificationSize));
  const float huRange[2] = {static_cast<float>(RaycastTransferTables::kHuMin),
                            static_cast<float>(RaycastTransferTables::kHuMax)};
  program_->SetUniform2f("tableHuRange", huRange);
}

void RaycastUniforms::setClipping(vtkPlaneCollection* planes) {
  float equations[kMaxClippingPlanes][4] = {};
  const int count = planes ? planes->GetNumberOfItems() : 0;
  if (count > kMaxClippingPlanes)
    throw std::invalid_argument(std::to_string(count) + " clipping planes given, at most " +
                                std::to_string(kMaxClippingPlanes) + " are supported");
  for (int p = 0; p < count; ++p) {
    vtkPlane* plane = planes->GetItem(p);
    const double* n = plane->GetNormal();
    const double* o = plane->GetOrigin();
    for (int a = 0; a < 3; ++a) equations[p][a] = static_cast<float>(n[a]);
    equations[p][3] = static_cast<float>(-(n[0] * o[0] + n[1] * o[1] + n[2] * o[2]));
  }
  program_->SetUniformi("clipPlaneCount", count);
  program_->SetUniform4fv("clipPlanes", kMaxClippingPlanes, equations);
}

void RaycastUniforms::setCropping(const std::optional<CroppingRegions>& cropping,
                                  const std::array<double, 16>& indexToData) {
  program_->SetUniformi("croppingEnabled", cropping ? 1 : 0);
  if (!cropping) return;
  program_->SetUniformi("croppingFlags", cropping->flags());
  program_->SetUniform3f("croppingLow", cropping->low().data());
  program_->SetUniform3f("croppingHigh", cropping->high().data());
  setMatrix("indexToData", indexToData);
}

void RaycastUniforms::setSampling(const RaycastSampling& s) {
  program_->SetUniformf("stepMm", static_cast<float>(s.stepMm));
  program_->SetUniformf("earlyRayTermination", static_cast<float>(s.earlyTermination));
  program_->SetUniformi("jitterEnabled", s.jitter ? 1 : 0);
  const float lighting[4] = {static_cast<float>(s.lighting[0]), static_cast<float>(s.lighting[1]),
                             static_cast<float>(s.lighting[2]), static_cast<float>(s.lighting[3])};
  program_->SetUniform4f("lighting", lighting);
}

void RaycastUniforms::setMultiresolution(const VoiStepPolicy& policy,
                                         const std::array<double, 16>& indexToWorld) {
  program_->SetUniform3f("voiLow", policy.low().data());
  program_->SetUniform3f("voiHigh", policy.high().data());
  setMatrix("indexToWorld", indexToWorld);
  program_->SetUniformi("multiresN", policy.n());
  program_->SetUniformf("multiresLengthFactor",
                        static_cast<float>(policy.lengthFactor(policy.n())));
}

void RaycastUniforms::setTextureUnits(int volume, int preIntegrated, int classification, int depth,
                                      int blocks) {
  program_->SetUniformi("volumeHu", volume);
  program_->SetUniformi("preIntegrated", preIntegrated);
  program_->SetUniformi("classification", classification);
  program_->SetUniformi("opaqueDepth", depth);
  program_->SetUniformi("emptyBlocks", blocks);
}

void RaycastUniforms::setPhaseBlend(int nextVolume, double weight) {
  program_->SetUniformi("volumeHuNext", nextVolume);
  program_->SetUniformf("phaseWeight", static_cast<float>(weight));
}

}  // namespace cardio
