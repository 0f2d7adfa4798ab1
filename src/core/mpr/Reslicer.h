#pragma once
// Multiplanar reformatting on the CPU: a ReslicePlane sampled through a volume (or through a
// cardiac time of a 4D series), nearest or trilinear in HU, thin or as a thick slab (MIP, MinIP,
// mean), on several threads (rows split evenly between them). A MIP or MinIP slab is the
// field's exact extreme along each pixel's slab segment (core/mpr/LineExtreme: at the cell
// faces and the cubic's stationary points), not the best of its samples; a mean slab averages
// the lattice's samples. Planes whose rows, columns and
// slab run along voxel axes take a separable kernel (each voxel line interpolated once per row
// and slab sample); any other plane is sampled trilinearly point by point.
//
// Inside and outside: a sample is inside when its voxel index lies within the volume's physical
// extent, [-0.5, n - 0.5] on every axis (the voxel centres' box grown by half a voxel, as
// vtkImageReslice's default border); between the outermost voxel centres and that border the
// edge voxels extend. Samples outside are left out of a slab; a pixel with no sample inside is
// `padding` (-1024 HU unless set) and marked outside in the SliceImage.
// 4D: a cardiac time blends the two bracketing phases per sample, (1 - w) hu_k + w hu_k+1, the
// blend of TemporalBlend (and of the GPU's TWO_PHASES sampling) without its rounding to int16.
#include "core/PhaseSeries.h"
#include "core/mpr/ResliceInterpolation.h"
#include "core/mpr/ReslicePlane.h"
#include "core/mpr/SlabMode.h"
#include "core/mpr/SliceImage.h"
#include "core/Volume.h"

namespace cardio {

class Reslicer {
 public:
  struct Options {
    ResliceInterpolation interpolation = ResliceInterpolation::Linear;
    SlabMode mode = SlabMode::Thin;
    double slabMm = 0;         // slab thickness along the normal; ignored by Thin
    float padding = -1024.0f;  // HU of pixels outside the volume
    int threads = 0;           // 0: one per hardware thread
    // MIP and MinIP fold the lattice's samples instead of taking the field's exact extreme:
    // the sampled fold of before, kept as the benchmark's baseline (bench --suite mpr).
    bool sampledExtremes = false;
  };

  Reslicer() = default;
  explicit Reslicer(const Options& options) : options_(options) {}
  const Options& options() const { return options_; }

  // Throws std::invalid_argument for an empty volume or a bad slab (ResliceLattice::build).
  SliceImage reslice(const Volume& volume, const ReslicePlane& plane) const;
  // (1 - w) a + w b per sample; throws std::invalid_argument when the geometries differ or w
  // is outside [0, 1].
  SliceImage reslice(const Volume& a, const Volume& b, double w, const ReslicePlane& plane) const;
  // Cardiac time `fraction` of R-R (wrapping), the phases bracketing it blended.
  SliceImage reslice(const PhaseSeries& series, double fraction, const ReslicePlane& plane) const;

 private:
  Options options_;
};

}  // namespace cardio
