#pragma once
// `bench --suite mpr`: milliseconds per reslice of one view (512 x 512 by default), thin and as a
// 10 mm slab (MIP and mean), axis-aligned and oblique, by the multithreaded CPU Reslicer, the
// GLSL reslice (draw and read-back) and vtkImageReslice (what 3D Slicer reslices with), all
// trilinear on the same lattice, measured side by side in one run; each image is compared voxel
// by voxel with the image of vtkImageReslice's general path (max |HU| difference). Then the 4D
// cine: three views (axial, coronal, sagittal) at a cardiac time that advances every frame, the two
// bracketing phases blended, as frames per second against the rate the heart plays (phases x HR /
// 60), each path's views compared pixel by pixel with the other's at every frame's time. The MIP
// rows are timed also by the sampled fold the exact extreme replaced ("cpu-sampled",
// "gpu-sampled") and checked against brute force (MprExtremeBenchmark), and the MIP / MinIP
// section on the 1.7 x 1.7 x 2.5 mm phantom (MprExtremeBenchmark) runs between the two.
#include <functional>
#include <string>
#include <vector>

#include "bench/MprExtremeBenchmark.h"

namespace cardio {

struct MprSuiteConfig {
  std::string input;  // the static data set (the head CT)
  int size = 512;
  double spacingMm = 0.45;  // pixel spacing of the views
  double slabMm = 10.0;
  int repeats = 7;  // timed runs per row (the median is reported)
  int threads = 2;
  bool gpu = true;
  int errorStride = 16;       // the head CT's MIP rows: every 16th pixel against brute force
  MprExtremeConfig extremes;  // input "": the section is left out
  std::string cineInput = "phantom:phases=20";  // the 4D series of the cine rows
  int cineFrames = 40;
  double heartRateBpm = 75;
};

struct MprRecord {
  std::string view;  // "axial" or "oblique"
  std::string slab;  // "thin", "mip" or "mean"
  // "cpu", "gpu", "vtk" (vtkImageReslice as configured by default, optimised) or "vtk-general"
  // (its general path, SetOptimization(0)); for MIP also "cpu-sampled" and "gpu-sampled"
  std::string path;
  double ms = 0;
  double maxDiffVsVtk = 0;  // max |HU| against vtkImageReslice's general path
  int samples = 1;          // slab samples per pixel
  ExtremeError error;       // MIP rows: against brute force (pixels 0 otherwise)
};

struct MprCineRecord {
  std::string path;  // "cpu" or "gpu"
  int phases = 0, views = 3, size = 0, frames = 0;
  double fps = 0;        // frames of three views per second
  double targetFps = 0;  // phases x HR / 60
  // Max |HU| between this path's views and the other path's over every frame (-1: one path run)
  double maxDiffVsOther = -1;
};

struct MprSuiteResult {
  std::vector<MprRecord> rows;
  std::vector<MprExtremeRecord> extremes;
  std::vector<MprCineRecord> cine;
};

// Throws std::invalid_argument for a bad configuration, std::runtime_error for a missing GL.
MprSuiteResult runMprSuite(const MprSuiteConfig& config,
                           const std::function<void(const MprRecord&)>& onRow,
                           const std::function<void(const MprExtremeRecord&)>& onExtreme,
                           const std::function<void(const MprCineRecord&)>& onCine,
                           const std::function<void(const std::string&)>& progress);

// ms of vtk over ms of `path` for the same view and slab; 0 when a row is missing.
double speedupOverVtk(const std::vector<MprRecord>& rows, const std::string& view,
                      const std::string& slab, const std::string& path);

}  // namespace cardio
