#pragma once
// The per-frame uniforms of HWRC's raycast program: camera (inverse composite projection and
// viewport), volume placement (world -> index matrix, box, dimensions), clipping planes, cropping
// regions and sampling settings. Matrices are formed in double and handed to GLSL column-major.
#include <array>
#include <optional>

#include "core/raycast/CroppingRegions.h"
#include "core/raycast/VoiStepPolicy.h"

class vtkPlaneCollection;
class vtkRenderer;
class vtkShaderProgram;

namespace cardio {

class RaycastGeometry;

// Sampling settings read by every variant (blend mode, skipping and shading are #defines).
struct RaycastSampling {
  double stepMm;
  double earlyTermination;
  bool jitter;
  std::array<double, 4> lighting;  // ambient, diffuse, specular, specular power
};

class RaycastUniforms {
 public:
  explicit RaycastUniforms(vtkShaderProgram* program) : program_(program) {}

  // viewport: x, y, width, height in window pixels (vtkRenderer::GetTiledSizeAndOrigin).
  // The projection of the renderer's `viewport` {x, y, w, h}; rays are cast on the `pixels`
  // grid covering it (the viewport itself, or a reduced-resolution target's).
  void setCamera(vtkRenderer* renderer, const std::array<int, 4>& viewport,
                 const std::array<int, 4>& pixels);
  void setVolume(const RaycastGeometry& geometry, const double boxLow[3], const double boxHigh[3],
                 const std::array<int, 3>& blockCounts);
  // The most clipping planes the shaders hold (VTK's own mappers take 6).
  static constexpr int kMaxClippingPlanes = 16;
  // World-space planes; throws std::invalid_argument naming the count when there are more than
  // kMaxClippingPlanes (the mappers refuse such a frame before drawing it).
  void setClipping(vtkPlaneCollection* planes);
  // The cropping regions (none: no cropping) and the volume's index -> data matrix.
  void setCropping(const std::optional<CroppingRegions>& cropping,
                   const std::array<double, 16>& indexToData);
  void setSampling(const RaycastSampling& sampling);
  // The MULTIRES variant's VOI (world mm), n and large-segment length factor, and the volume's
  // index -> world matrix (shaders/multiresolution.glsl).
  void setMultiresolution(const VoiStepPolicy& policy, const std::array<double, 16>& indexToWorld);
  // Texture units of the samplers.
  void setTextureUnits(int volume, int preIntegrated, int classification, int depth, int blocks);
  // The TWO_PHASES variant's second phase: its texture unit and the weight w of
  // hu = mix(hu_k, hu_k+1, w) (paper 3.7).
  void setPhaseBlend(int nextVolume, double weight);

 private:
  void setMatrix(const char* name, const std::array<double, 16>& rowMajor);

  vtkShaderProgram* program_;
};

}  // namespace cardio
