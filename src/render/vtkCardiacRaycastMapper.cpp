#include "render/vtkCardiacRaycastMapper.h"

#include <vtkImageData.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtk_glew.h>

#include <stdexcept>

#include "core/PhaseSeries.h"
#include "render/PhaseTextureSet.h"
#include "render/PremultipliedOver.h"
#include "render/RaycastDepthTexture.h"
#include "render/RaycastEmptySpace.h"
#include "render/RaycastGeometry.h"
#include "render/RaycastProgram.h"
#include "render/RaycastTransferTables.h"
#include "render/RaycastUniforms.h"
#include "render/RaycastVolumeTexture.h"
#include "render/UpscaledTarget.h"

vtkStandardNewMacro(vtkCardiacRaycastMapper);

vtkCardiacRaycastMapper::vtkCardiacRaycastMapper()
    : Program(std::make_unique<cardio::RaycastProgram>()),
      VolumeTexture(std::make_unique<cardio::RaycastVolumeTexture>()),
      Tables(std::make_unique<cardio::RaycastTransferTables>()),
      EmptySpace(std::make_unique<cardio::RaycastEmptySpace>()),
      Depth(std::make_unique<cardio::RaycastDepthTexture>()),
      Upscaled(std::make_unique<cardio::UpscaledTarget>()) {}

vtkCardiacRaycastMapper::~vtkCardiacRaycastMapper() = default;

void vtkCardiacRaycastMapper::SetFragmentShader(const std::string& name) {
  // The old quad helper releases its GL objects itself, making its window current to do so.
  this->Program = std::make_unique<cardio::RaycastProgram>(name);
  this->Modified();
}

void vtkCardiacRaycastMapper::SetPhaseSeries(const cardio::PhaseSeries& series) {
  this->SetPhaseSeries(std::make_shared<const cardio::PhaseSeries>(series));
}

void vtkCardiacRaycastMapper::SetPhaseSeries(std::shared_ptr<const cardio::PhaseSeries> series) {
  this->RemovePhaseSeries();
  this->PhaseTextures = std::make_unique<cardio::PhaseTextureSet>(std::move(series));
  this->PhaseTextures->setMemoryBudget(this->PhaseMemoryBudget);
  this->SetStreamingPrefetch(this->StreamingPrefetch);
  this->SetPerPhaseSkipGrid(this->PerPhaseSkipGrid);
  this->FirstPhase = this->SecondPhase = 0;
  this->Weight = 0.0;
  this->SetInputData(this->PhaseTextures->geometryImage());
}

void vtkCardiacRaycastMapper::RemovePhaseSeries() {
  if (!this->PhaseTextures) return;
  // Free the textures in their own context (none yet when the series was never drawn).
  if (vtkOpenGLRenderWindow* context = this->PhaseTextures->context()) {
    context->MakeCurrent();
    this->PhaseTextures->release(context);
  }
  if (this->GetDataSetInput() == this->PhaseTextures->geometryImage())
    this->SetInputConnection(nullptr);
  this->PhaseTextures.reset();
  this->Modified();
}

void vtkCardiacRaycastMapper::SetCardiacTime(double fraction) {
  if (!this->PhaseTextures)
    throw std::logic_error("HWRC: SetCardiacTime needs a phase series (SetPhaseSeries)");
  const auto bracket = this->PhaseTextures->series().bracket(fraction);
  this->FirstPhase = bracket.first;
  this->SecondPhase = bracket.second;
  this->Weight = bracket.weight;
  this->Modified();
}

void vtkCardiacRaycastMapper::SetPhase(int k) {
  const std::size_t count = this->PhaseTextures ? this->PhaseTextures->size() : 0;
  if (k < 0 || static_cast<std::size_t>(k) >= count)
    throw std::out_of_range("HWRC: phase " + std::to_string(k) +
                            " does not exist, the series has " + std::to_string(count) + " phases");
  this->FirstPhase = this->SecondPhase = static_cast<std::size_t>(k);
  this->Weight = 0.0;
  this->Modified();
}

double vtkCardiacRaycastMapper::GetPhaseWeight() const {
  return this->BlendsTwoPhases() ? this->Weight : 0.0;
}

bool vtkCardiacRaycastMapper::BlendsTwoPhases() const {
  return this->PhaseTextures && this->TemporalInterpolation && this->Weight > 0.0 &&
         this->FirstPhase != this->SecondPhase;
}

void vtkCardiacRaycastMapper::SetPhaseMemoryBudget(std::size_t bytes) {
  this->PhaseMemoryBudget = bytes;
  if (this->PhaseTextures) this->PhaseTextures->setMemoryBudget(bytes);
  this->Modified();
}

void vtkCardiacRaycastMapper::SetStreamingPrefetch(int mode) {
  using Prefetch = cardio::PhaseTextureSet::Prefetch;
  this->StreamingPrefetch =
      mode == PREFETCH_ALWAYS || mode == PREFETCH_NEVER ? mode : PREFETCH_AUTO;
  if (this->PhaseTextures)
    this->PhaseTextures->setPrefetch(this->StreamingPrefetch == PREFETCH_ALWAYS  ? Prefetch::Always
                                     : this->StreamingPrefetch == PREFETCH_NEVER ? Prefetch::Never
                                                                                 : Prefetch::Auto);
  this->Modified();
}

void vtkCardiacRaycastMapper::SetPerPhaseSkipGrid(bool perPhase) {
  this->PerPhaseSkipGrid = perPhase;
  if (this->PhaseTextures)
    this->PhaseTextures->setSkipGrid(perPhase ? cardio::PhaseTextureSet::SkipGrid::PerPhase
                                              : cardio::PhaseTextureSet::SkipGrid::Union);
  this->Modified();
}

double vtkCardiacRaycastMapper::GetEmptyBlockFraction() const {
  return this->PhaseTextures ? this->PhaseTextures->emptyFraction() : 0.0;
}

std::string vtkCardiacRaycastMapper::GetPhaseResidency() const {
  if (!this->PhaseTextures) return "no phase series";
  const cardio::PhaseTextureSet& set = *this->PhaseTextures;
  const std::string n = std::to_string(set.size());
  const std::string budget = " (budget: " + set.budgetSource() + ")";
  if (!set.context()) return "not drawn yet: " + n + " phases";
  if (set.residency() == cardio::PhaseTextureSet::Residency::AllPhases)
    return "all " + n + " phases resident" + budget;
  const std::string filling = set.prefetching()
                                  ? " filled ahead through " +
                                        std::to_string(cardio::PhaseTextureSet::kStagingBuffers) +
                                        " pixel buffers"
                                  : " uploaded as each phase enters it";
  return "streaming ring of " + std::to_string(set.capacity()) + " of " + n + " phases" + filling +
         budget;
}

std::size_t vtkCardiacRaycastMapper::GetPhaseTextureBytes() const {
  return this->PhaseTextures ? this->PhaseTextures->gpuBytes() : 0;
}

int vtkCardiacRaycastMapper::GetVolumeUploadCount() const {
  return this->VolumeTexture->uploadCount() +
         (this->PhaseTextures ? this->PhaseTextures->uploadCount() : 0);
}

int vtkCardiacRaycastMapper::GetPrefetchedUploadCount() const {
  return this->PhaseTextures ? this->PhaseTextures->prefetchedUploadCount() : 0;
}

int vtkCardiacRaycastMapper::GetSynchronousUploadCount() const {
  return this->PhaseTextures ? this->PhaseTextures->synchronousUploadCount() : 0;
}

vtkTextureObject* vtkCardiacRaycastMapper::VolumeTextureShown() const {
  return this->PhaseTextures ? this->PhaseTextures->texture(this->FirstPhase)
                             : this->VolumeTexture->texture();
}

void vtkCardiacRaycastMapper::SetMultiresolution(
    const std::optional<cardio::VoiStepPolicy>& policy) {
  this->Multiresolution = policy;
  this->Modified();
}

int vtkCardiacRaycastMapper::GetProgramCompileCount() const {
  return this->Program->compileCount();
}

bool vtkCardiacRaycastMapper::UsesMultiresolution() {
  return this->Multiresolution && this->GetBlendMode() == COMPOSITE_BLEND;
}

int vtkCardiacRaycastMapper::GetTableBuildCount() const { return this->Tables->buildCount(); }

bool vtkCardiacRaycastMapper::IsSupported(vtkRenderWindow* window) {
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!gl) return false;
  gl->Initialize();
  gl->MakeCurrent();
  cardio::RaycastProgram program;
  const bool ok =
      program.prepare(gl, VariantDefines(COMPOSITE_BLEND, true, false, false, false)).empty();
  program.release(gl);
  return ok;
}

std::string vtkCardiacRaycastMapper::VariantDefines(int blendMode, bool skipEmpty, bool shading,
                                                    bool twoPhases, bool multires) {
  const int mode = blendMode == MAXIMUM_INTENSITY_BLEND   ? 1
                   : blendMode == MINIMUM_INTENSITY_BLEND ? 2
                                                          : 0;
  return "#define BLEND_MODE " + std::to_string(mode) + "\n#define SKIP_EMPTY " +
         std::to_string(skipEmpty ? 1 : 0) + "\n#define SHADING " +
         std::to_string(shading ? 1 : 0) + "\n#define MULTIRES " +
         std::to_string(multires ? 1 : 0) + "\n" + (twoPhases ? "#define TWO_PHASES 1\n" : "");
}

vtkImageData* vtkCardiacRaycastMapper::ValidatedInput() {
  // A phase series carries its voxels in its textures; its input image only has the geometry.
  vtkImageData* image =
      this->PhaseTextures ? this->PhaseTextures->geometryImage() : this->Int16Input("HWRC");
  if (!image) return nullptr;
  const int mode = this->GetBlendMode();
  if (mode != COMPOSITE_BLEND && mode != MAXIMUM_INTENSITY_BLEND &&
      mode != MINIMUM_INTENSITY_BLEND) {
    this->Fail("HWRC: only composite, MIP and MinIP blend modes are implemented");
    return nullptr;
  }
  return image;
}

bool vtkCardiacRaycastMapper::PrepareResources(vtkOpenGLRenderWindow* window, vtkImageData* image) {
  const bool skip = this->EmptySpaceSkipping && this->GetBlendMode() == COMPOSITE_BLEND;
  const std::string problem = this->Program->prepare(
      window, VariantDefines(this->GetBlendMode(), skip, this->Shading, this->BlendsTwoPhases(),
                             this->UsesMultiresolution()));
  if (!problem.empty()) {
    this->Fail(problem);
    return false;
  }
  try {
    if (this->PhaseTextures)
      this->PhaseTextures->update(window, this->FirstPhase);
    else
      this->VolumeTexture->update(window, image);
    if (this->TransferFunctionTime > this->TablesTime ||
        !this->Tables->preIntegrated()->GetHandle()) {
      this->Tables->update(window, this->TransferFunction);
      this->TablesTime.Modified();
    }
    if (skip && this->PhaseTextures)
      this->PhaseTextures->updateEmptySpace(
          window, this->TransferFunction, this->TransferFunctionTime.GetMTime(),
          cardio::RaycastTransferTables::binWidth(), this->FirstPhase,
          this->BlendsTwoPhases() ? this->SecondPhase : this->FirstPhase);
    else if (skip)
      this->EmptySpace->update(window, image, this->VolumeTexture->uploadCount(),
                               this->TransferFunction, this->TransferFunctionTime.GetMTime(),
                               cardio::RaycastTransferTables::binWidth());
  } catch (const std::exception& e) {
    this->Fail(e.what());
    return false;
  }
  return true;
}

void vtkCardiacRaycastMapper::Draw(vtkRenderer* renderer, vtkVolume* volume, vtkImageData* image) {
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  std::array<int, 4> viewport;
  renderer->GetTiledSizeAndOrigin(&viewport[2], &viewport[3], &viewport[0], &viewport[1]);
  if (viewport[2] < 1 || viewport[3] < 1) return;
  this->Depth->capture(window, viewport[0], viewport[1], viewport[2], viewport[3]);

  const cardio::PremultipliedOver blending(window->GetState());
  const vtkOpenGLState::ScopedglViewport savedViewport(window->GetState());
  // The pixel grid the rays are cast on: the viewport's, or the reduced target's.
  const bool reduced = this->RenderScale < 1.0;
  std::array<int, 4> pixels = viewport;
  try {
    if (reduced)
      pixels = this->Upscaled->begin(window, viewport[2], viewport[3], this->RenderScale);
  } catch (const std::exception& e) {
    this->Fail(e.what());
    return;
  }

  vtkShaderProgram* program = this->Program->bind(window);
  const bool skip = this->EmptySpaceSkipping && this->GetBlendMode() == COMPOSITE_BLEND;
  const bool twoPhases = this->BlendsTwoPhases();
  vtkTextureObject* blockFlags = !skip                 ? nullptr
                                 : this->PhaseTextures ? this->PhaseTextures->emptyFlags()
                                                       : this->EmptySpace->flags();
  vtkTextureObject* textures[6] = {
      this->VolumeTextureShown(),
      this->Tables->preIntegrated(),
      this->Tables->classification(),
      this->Depth->texture(),
      blockFlags,
      twoPhases ? this->PhaseTextures->texture(this->SecondPhase) : nullptr};
  for (vtkTextureObject* t : textures)
    if (t) t->Activate();
  // Without skipping the block sampler shares the volume's unit (both are 3D samplers).
  const int volumeUnit = textures[0]->GetTextureUnit();
  cardio::RaycastUniforms uniforms(program);
  uniforms.setTextureUnits(volumeUnit, textures[1]->GetTextureUnit(), textures[2]->GetTextureUnit(),
                           textures[3]->GetTextureUnit(),
                           skip ? textures[4]->GetTextureUnit() : volumeUnit);
  if (twoPhases) uniforms.setPhaseBlend(textures[5]->GetTextureUnit(), this->Weight);

  const cardio::RaycastGeometry geometry(image, volume);
  double low[3], high[3];
  geometry.box(low, high);
  const std::array<int, 3> blocks = !skip                 ? std::array<int, 3>{1, 1, 1}
                                    : this->PhaseTextures ? this->PhaseTextures->blockCounts()
                                                          : this->EmptySpace->grid()->blockCounts();
  uniforms.setCamera(renderer, viewport, pixels);
  uniforms.setVolume(geometry, low, high, blocks);
  uniforms.setClipping(this->GetClippingPlanes());
  uniforms.setCropping(this->FrameCropping, geometry.indexToData());
  vtkVolumeProperty* property = volume->GetProperty();
  uniforms.setSampling({this->SampleStep * geometry.smallestSpacing(),
                        this->EarlyRayTermination,
                        this->Jitter,
                        {property->GetAmbient(), property->GetDiffuse(), property->GetSpecular(),
                         property->GetSpecularPower()}});
  if (this->UsesMultiresolution())
    uniforms.setMultiresolution(*this->Multiresolution, geometry.indexToWorld());
  this->Program->draw();

  for (vtkTextureObject* t : textures)
    if (t) t->Deactivate();
  if (reduced) this->Upscaled->end(window, viewport);
}

double* vtkCardiacRaycastMapper::GetBounds() {
  if (this->PhaseTextures) {
    cardio::RaycastGeometry::dataBounds(this->PhaseTextures->geometryImage(), this->Bounds);
    return this->Bounds;
  }
  return this->Superclass::GetBounds();
}

void vtkCardiacRaycastMapper::ReleaseGraphicsResources(vtkWindow* window) {
  this->Program->release(window);
  this->VolumeTexture->release(window);
  this->Tables->release(window);
  this->EmptySpace->release(window);
  this->Depth->release(window);
  this->Upscaled->release(window);
  if (this->PhaseTextures) this->PhaseTextures->release(window);
  this->TablesTime = vtkTimeStamp();
}

void vtkCardiacRaycastMapper::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleStep: " << this->SampleStep << " voxels\n"
     << indent << "EarlyRayTermination: " << this->EarlyRayTermination << "\n"
     << indent << "Jitter: " << (this->Jitter ? "on" : "off") << "\n"
     << indent << "EmptySpaceSkipping: " << (this->EmptySpaceSkipping ? "on" : "off") << "\n"
     << indent << "Shading: " << (this->Shading ? "on" : "off") << "\n"
     << indent << "RenderScale: " << this->RenderScale << "\n"
     << indent << "VolumeUploadCount: " << this->GetVolumeUploadCount() << "\n"
     << indent << "TableBuildCount: " << this->GetTableBuildCount() << "\n"
     << indent << "PhaseSeries: "
     << (this->PhaseTextures
             ? std::to_string(this->PhaseTextures->size()) + " phases, showing " +
                   std::to_string(this->FirstPhase) + " / " + std::to_string(this->SecondPhase) +
                   " at weight " + std::to_string(this->GetPhaseWeight())
             : std::string("none"))
     << "\n"
     << indent << "PhaseResidency: " << this->GetPhaseResidency() << "\n"
     << indent << "StreamingPrefetch: "
     << (this->StreamingPrefetch == PREFETCH_ALWAYS  ? "always"
         : this->StreamingPrefetch == PREFETCH_NEVER ? "never"
                                                     : "auto")
     << "\n"
     << indent << "PerPhaseSkipGrid: " << (this->PerPhaseSkipGrid ? "on" : "off") << "\n"
     << indent << "Multiresolution: "
     << (this->Multiresolution ? this->Multiresolution->describe() : std::string("off")) << "\n"
     << indent << "TemporalInterpolation: " << (this->TemporalInterpolation ? "on" : "off") << "\n"
     << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}
