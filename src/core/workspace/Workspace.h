#pragma once
// What a study's session needs to come back as it was: the window layout and MPR planes (the
// fields of gui/LayoutState, copied so that core does not depend on gui), window/level, the
// transfer function, the 3D camera, the cardiac time and the measurements. Plain data; JSON
// through toJson/fromJson (io/export/WorkspaceFile puts it on disk). Doubles are written as the
// shortest text that reads back to the same double, so a save and load is bit-exact.
#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/workspace/Measurement.h"
#include "core/workspace/StudyIdentity.h"
#include "core/raycast/TransferFunction.h"
#include "core/VolumeGeometry.h"

namespace cardio {

struct WorkspaceViewState {  // gui/LayoutState's MprViewState
  std::string name;          // "axial" | "coronal" | "sagittal"
  double slabMm = 0;
  std::string mode = "thin";  // thin | mip | minip | mean
  double zoom = 1;
  bool operator==(const WorkspaceViewState& o) const;
};

struct WorkspaceCamera {  // the 3D view's vtkCamera
  Vec3 position{0, 0, 1};
  Vec3 focalPoint{0, 0, 0};
  Vec3 viewUp{0, 1, 0};
  double viewAngle = 30;  // degrees
  bool operator==(const WorkspaceCamera& o) const;
};

// A field of a workspace that is wrong: `field` is its JSON path ("measurements[2].points"),
// what() says what is wrong with it and names the field.
struct WorkspaceFieldError : std::invalid_argument {
  WorkspaceFieldError(const std::string& field, const std::string& problem);
  std::string field;
};

struct Workspace {
  // Version 2 added the identity; version 1 files still load, with no identity.
  static constexpr int kFormatVersion = 2;

  std::string study;  // where it was opened from (the input's absolute path or the phantom spec)
  // Which study it belongs to (UIDs, geometry and content hashes); nullopt in a version 1 file
  // or one saved without it: such a workspace cannot be verified to be any study's.
  std::optional<StudyIdentity> identity;
  // gui/LayoutState
  std::string layout = "2x2";  // "2x2" | "1x3" | "single"
  std::string maximised;       // "" or a view name ("axial", ..., "3d")
  Vec3 crosshair{0, 0, 0};     // world LPS mm
  std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major, orthonormal
  double window = 600, level = 200;                           // HU
  std::vector<WorkspaceViewState> views;
  // The scene
  std::optional<TransferFunction> transferFunction;  // nullopt: the view's default
  std::optional<WorkspaceCamera> camera;             // nullopt: the default view
  // The phase shown (the nearest one while the views interpolate in time): the phase an
  // all-phases ROI's statistics are taken at (core/analysis/RoiStatistics roiPhase).
  std::size_t phase = 0;
  double cardiacTime = 0;  // R-R fraction shown, [0, 1)
  bool playing = true;     // the cine plays (false: paused at phase/cardiacTime)
  // Measurements (MeasurementSet::all / nextId)
  std::vector<Measurement> measurements;
  int nextMeasurementId = 1;

  // Throws WorkspaceFieldError for the first wrong field: a number that is not finite, an
  // unknown layout or slab mode, a non-positive zoom or window, a rotation that is not
  // orthonormal (1e-6), a cardiac time outside [0, 1), an invalid measurement (naming it),
  // duplicate measurement ids or nextMeasurementId not above them.
  void validate() const;
  // JSON text, {"format": "cardio4d-workspace", "version": 2, ...}; validates first.
  std::string toJson() const;
  // Throws WorkspaceFieldError naming the field: not JSON (field ""), not a workspace, an
  // unknown version (1 and 2 are read), a malformed identity ("identity.content_hash"), a missing
  // field, a wrong type (a null where a number belongs: a NaN written by another program), then
  // validate().
  static Workspace fromJson(const std::string& text);

  // Why this workspace must not be restored on `study`, "" when it belongs to it: "it was saved
  // without a study identity (...): it cannot be verified to be this study's" or "it belongs to
  // another study: the voxel content differs (...)".
  std::string mismatch(const StudyIdentity& study) const;

  bool operator==(const Workspace& o) const;  // measurements and doubles compared exactly
  bool operator!=(const Workspace& o) const { return !(*this == o); }
};

}  // namespace cardio
