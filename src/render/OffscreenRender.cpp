#include "render/OffscreenRender.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <vtkCamera.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkFramebufferPass.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextureObject.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include "core/raycast/ExactRaycaster.h"
#include "core/Median.h"
#include "io/volume/VtkImageConversion.h"
#include "render/FloatTarget.h"
#include "render/VtkVolumeProperty.h"
#include "render/vtkCardiacRaycastMapper.h"
#include "render/vtkTextureSlicerMapper.h"
#include "render/SharedXDisplay.h"

namespace cardio {

namespace {

using Clock = std::chrono::steady_clock;

template <typename Render>
double medianMilliseconds(int repeats, Render render) {
  std::vector<double> ms;
  for (int r = 0; r < std::max(repeats, 1); ++r) {
    const auto start = Clock::now();
    render();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  return median(ms);
}

// One raycaster (one skip grid) for every camera of the request.
template <typename Raycaster, typename Settings>
RenderResult renderRays(const Raycaster& raycaster, const Settings& settings, const Volume& volume,
                        const RenderRequest& request) {
  std::vector<RayCamera> rays;
  for (const auto& camera : requestCameras(volume.geometry(), request))
    rays.push_back(rayCamera(camera, request.width, request.height));
  std::vector<RgbaImage> images(rays.size());
  RenderResult result;
  result.milliseconds = medianMilliseconds(request.repeats, [&] {
    for (std::size_t e = 0; e < rays.size(); ++e) images[e] = raycaster.render(rays[e], settings);
  });
  result.image = std::move(images[0]);
  if (images.size() > 1) result.rightEye = std::move(images[1]);
  return result;
}

RenderResult renderSoftware(const Volume& volume, const TransferFunction& tf,
                            const RenderRequest& request, RaycastSettings settings,
                            const PreIntegrationRange& table = {}) {
  const SoftwareRaycaster raycaster(volume, tf, table);
  settings.blend = request.blend;
  settings.background = request.background;
  RenderResult result = renderRays(raycaster, settings, volume, request);
  result.step = settings.stepVoxels;
  return result;
}

RenderResult renderSoftrc(const Volume& volume, const TransferFunction& tf,
                          const RenderRequest& request) {
  RaycastSettings settings;
  settings.stepVoxels = request.step;
  settings.earlyTermination = request.earlyTermination;
  settings.jitter = request.jitter;
  settings.multires = request.multires;
  return renderSoftware(volume, tf, request, settings);
}

RenderResult renderReference(const Volume& volume, const TransferFunction& tf,
                             const RenderRequest& request) {
  PreIntegrationRange table;
  table.size = kReferencePreIntegrationSize;
  return renderSoftware(volume, tf, request, RaycastSettings::reference(), table);
}

// The independent ground truth (core/raycast/ExactRaycaster): no step, no jitter, no early
// termination.
RenderResult renderExact(const Volume& volume, const TransferFunction& tf,
                         const RenderRequest& request) {
  const ExactRaycaster raycaster(volume, tf);
  ExactSettings settings;
  settings.blend = request.blend == BlendMode::Mip     ? ExactBlend::Mip
                   : request.blend == BlendMode::MinIp ? ExactBlend::MinIp
                                                       : ExactBlend::Composite;
  settings.background = request.background;
  RenderResult result = renderRays(raycaster, settings, volume, request);
  result.step = 0.0;  // continuous: no sampling step
  return result;
}

// Renders with a VTK volume mapper in an off-screen window; the first render (texture upload,
// shader compilation) is not timed. Our mapper draws into an RGBA32F target, so its image keeps
// float precision; VTK 9.1's vtkGPUVolumeRayCastMapper draws nothing inside a
// vtkFramebufferPass, so VTK's mappers are read back from the 8-bit window.
RenderResult renderWithVtk(const Volume& volume, const TransferFunction& tf,
                           const RenderRequest& request, vtkVolumeMapper* mapper,
                           bool floatTarget) {
  // A mapper drawing a phase series already has its placeholder input.
  const auto* ours = vtkCardiacRaycastMapper::SafeDownCast(mapper);
  const auto image = toVtkImage(volume);
  if (!ours || !ours->HasPhaseSeries()) mapper->SetInputData(image);
  switch (request.blend) {
    case BlendMode::Mip:
      mapper->SetBlendModeToMaximumIntensity();
      break;
    case BlendMode::MinIp:
      mapper->SetBlendModeToMinimumIntensity();
      break;
    default:
      mapper->SetBlendModeToComposite();
  }
  vtkNew<vtkVolume> actor;
  actor->SetMapper(mapper);
  actor->SetProperty(makeVolumeProperty(tf));
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(actor);
  renderer->SetBackground(request.background[0], request.background[1], request.background[2]);
  renderer->SetBackgroundAlpha(0.0);
  const auto cameras = requestCameras(volume.geometry(), request);
  renderer->SetActiveCamera(cameras[0]);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFramebufferPass> target;
  target->SetDelegatePass(steps);
  target->SetColorFormat(vtkTextureObject::Float32);
  target->SetDepthFormat(vtkTextureObject::Float32);
  if (floatTarget) renderer->SetPass(target);
  vtkNew<vtkRenderWindow> window;
  attachSharedXDisplay(window);
  window->SetOffScreenRendering(1);
  window->SetAlphaBitPlanes(1);
  window->SetMultiSamples(0);
  window->SetSize(request.width, request.height);
  window->AddRenderer(renderer);
  auto renderEye = [&](std::size_t e) {
    renderer->SetActiveCamera(cameras[e]);
    window->Render();
    window->WaitForCompletion();
  };
  auto download = [&] {
    return floatTarget ? downloadColor(window, target, request.width, request.height)
                       : readWindow(window, request.width, request.height);
  };
  renderEye(0);
  if (ours)
    if (!ours->GetLastError().empty())
      throw std::runtime_error("hwrc cannot render on this GL: " + ours->GetLastError());
  RenderResult result;
  result.step = request.step;
  result.milliseconds = medianMilliseconds(request.repeats, [&] {
    for (std::size_t e = 0; e < cameras.size(); ++e) renderEye(e);
  });
  // The images, after the timing as for a mono frame (the last eye drawn is still in the target).
  if (cameras.size() > 1) {
    result.rightEye = download();
    renderEye(0);
  }
  result.image = download();
  if (ours) result.volumeUploads = ours->GetVolumeUploadCount();
  if (const auto* slicer = vtkTextureSlicerMapper::SafeDownCast(mapper))
    result.volumeUploads = slicer->GetVolumeUploadCount();
  return result;
}

void configureHwrc(vtkCardiacRaycastMapper* mapper, const TransferFunction& tf,
                   const RenderRequest& request) {
  mapper->SetTransferFunction(tf);
  mapper->SetSampleStep(request.step);
  mapper->SetEarlyRayTermination(request.earlyTermination);
  mapper->SetJitter(request.jitter);
  mapper->SetMultiresolution(request.multires);
  mapper->SetRenderScale(request.renderScale);
}

RenderResult renderHwrc(const Volume& volume, const TransferFunction& tf,
                        const RenderRequest& request) {
  vtkNew<vtkCardiacRaycastMapper> mapper;
  configureHwrc(mapper, tf, request);
  return renderWithVtk(volume, tf, request, mapper, true);
}

// Paper 3.7: every phase resident, the two bracketing the cardiac time blended per sample.
RenderResult renderHwrcAtTime(const PhaseSeries& series, const TransferFunction& tf,
                              const RenderRequest& request) {
  vtkNew<vtkCardiacRaycastMapper> mapper;
  configureHwrc(mapper, tf, request);
  mapper->SetPhaseSeries(series);
  mapper->SetCardiacTime(*request.cardiacTime);
  return renderWithVtk(series.phase(0).volume, tf, request, mapper, true);
}

double stepMm(const Volume& volume, const RenderRequest& request) {
  const Vec3& s = volume.spacing();
  return request.step * std::min({s[0], s[1], s[2]});
}

RenderResult renderVtkGpu(const Volume& volume, const TransferFunction& tf,
                          const RenderRequest& request) {
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetLockSampleDistanceToInputSpacing(0);
  mapper->SetSampleDistance(stepMm(volume, request));
  mapper->SetUseJittering(request.jitter);  // VTK 9.1 ends rays at a fixed 1 - 1/255
  return renderWithVtk(volume, tf, request, mapper, false);
}

RenderResult renderVtkCpu(const Volume& volume, const TransferFunction& tf,
                          const RenderRequest& request) {
  vtkNew<vtkFixedPointVolumeRayCastMapper> mapper;
  mapper->AutoAdjustSampleDistancesOff();
  mapper->LockSampleDistanceToInputSpacingOff();
  mapper->SetSampleDistance(stepMm(volume, request));
  mapper->SetInteractiveSampleDistance(stepMm(volume, request));
  mapper->SetImageSampleDistance(1.0);
  return renderWithVtk(volume, tf, request, mapper, false);
}

void validate(const RenderRequest& r) {
  if (!(r.step > 0) || !std::isfinite(r.step))
    throw std::invalid_argument("render: step must be a positive number of voxels");
  if (r.width <= 0 || r.height <= 0 || r.width > 16384 || r.height > 16384)
    throw std::invalid_argument("render: bad image size " + std::to_string(r.width) + "x" +
                                std::to_string(r.height));
  if (r.repeats < 1) throw std::invalid_argument("render: repeats must be at least 1");
  if (!(r.renderScale > 0 && r.renderScale <= 1))
    throw std::invalid_argument("render: render scale must be in (0, 1]");
  if (r.renderScale < 1 && r.mapper != "hwrc")
    throw std::invalid_argument("render: a reduced render scale is implemented by hwrc, not " +
                                r.mapper);
  if (r.multires && r.mapper != "hwrc" && r.mapper != "softrc")
    throw std::invalid_argument("render: multiresolution is implemented by hwrc and softrc, not " +
                                r.mapper);
}

}  // namespace

const std::map<std::string, MapperFunction>& mapperTable() {
  static const std::map<std::string, MapperFunction> table = {
      {"hwrc", renderHwrc},
      {"softrc", renderSoftrc},
      {"reference", renderReference},
      {"exact", renderExact},
      {"vtk-gpu", renderVtkGpu},
      {"vtk-cpu", renderVtkCpu},
      {"3dtm",
       [](const Volume& v, const TransferFunction& tf, const RenderRequest& r) {
         vtkNew<vtkTextureSlicerMapper> m;
         m->SetTransferFunction(tf);
         m->SetSliceStep(r.step);
         RenderResult out = renderWithVtk(v, tf, r, m, true);
         if (!m->GetLastError().empty())
           throw std::runtime_error("3dtm cannot render on this GL: " + m->GetLastError());
         return out;
       }},
  };
  return table;
}

std::vector<vtkSmartPointer<vtkCamera>> requestCameras(const VolumeGeometry& geometry,
                                                       const RenderRequest& request) {
  auto mono = makeCamera(geometry, request.view);
  if (!request.stereo) return {mono};
  const StereoRig rig =
      StereoCamera::rig(mono, double(request.height) / request.width, *request.stereo);
  return {StereoCamera::eyeCamera(mono, rig, StereoEye::Left),
          StereoCamera::eyeCamera(mono, rig, StereoEye::Right)};
}

std::vector<std::string> mapperNames() {
  std::vector<std::string> names;
  for (const auto& [name, fn] : mapperTable()) names.push_back(name);
  return names;
}

RenderResult renderTimed(const Volume& volume, const TransferFunction& tf,
                         const RenderRequest& request) {
  const auto it = mapperTable().find(request.mapper);
  if (it == mapperTable().end()) {
    std::string known;
    for (const auto& name : mapperNames()) known += (known.empty() ? "" : ", ") + name;
    throw std::invalid_argument("unknown mapper '" + request.mapper + "' (known: " + known + ")");
  }
  validate(request);
  return it->second(volume, tf, request);
}

std::size_t nearerPhase(const PhaseSeries& series, double fraction) {
  const PhaseSeries::Bracket b = series.bracket(fraction - std::floor(fraction));
  return b.weight >= 0.5 ? b.second : b.first;
}

RenderResult renderSeries(const PhaseSeries& series, std::size_t phase, const TransferFunction& tf,
                          const RenderRequest& request) {
  if (!request.cardiacTime) return renderTimed(series.phase(phase).volume, tf, request);
  if (!std::isfinite(*request.cardiacTime))
    throw std::invalid_argument("render: cardiac time is not a number");
  if (request.mapper != "hwrc")
    return renderTimed(series.phase(nearerPhase(series, *request.cardiacTime)).volume, tf, request);
  validate(request);
  return renderHwrcAtTime(series, tf, request);
}

RgbaImage renderImage(const Volume& volume, const TransferFunction& tf,
                      const RenderRequest& request) {
  return renderTimed(volume, tf, request).image;
}

RenderResult renderVtkMapper(const Volume& volume, const TransferFunction& tf,
                             const RenderRequest& request, vtkVolumeMapper* mapper) {
  validate(request);
  return renderWithVtk(volume, tf, request, mapper, false);
}

}  // namespace cardio
