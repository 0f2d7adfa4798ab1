#pragma once
// EXACT: a ground truth for the optics of RENDERING.md that shares no code with the raycasters
// (no pre-integration table, no sample schedule, no empty-space grid, its own ray-box code).
// Each pixel ray is cut at every voxel-cell face it crosses; inside a cell the trilinear HU is
// a cubic in the ray parameter, which is cut again at its turning points and wherever it crosses
// a transfer-function node, so that on every piece HU is monotone and colour and opacity are one
// linear segment of the TF. The emission-absorption integral (paper eq. 6) over each piece is
// taken by 3-point Gauss-Legendre collocation, halved until halving changes the piece's opacity
// and premultiplied colour by less than `tolerance`, and the pieces are composited front to
// back (eq. 7-8) without early termination or jitter. Slow by design: a reference, not a viewer.
#include <vector>

#include "core/raycast/RayCamera.h"
#include "core/raycast/RgbaImage.h"
#include "core/raycast/TransferFunction.h"
#include "core/Volume.h"

namespace cardio {

enum class ExactBlend { Composite, Mip, MinIp };

struct ExactSettings {
  ExactBlend blend = ExactBlend::Composite;
  Rgb background{0.0, 0.0, 0.0};
  double tolerance = 1e-6;  // largest change of a piece's opacity or colour when it is halved
  int threads = 0;          // 0: std::thread::hardware_concurrency()
};

// What one ray carries out of the volume, before the background: premultiplied colour and
// opacity (composite), or the TF at the extreme HU with its opacity (MIP / MinIP).
struct ExactRadiance {
  Rgb colour{0.0, 0.0, 0.0};
  double alpha = 0.0;
  bool hit = false;  // the ray met the box
};

class ExactRaycaster {
 public:
  // Keeps a reference to `volume` (it must outlive the raycaster). Throws std::invalid_argument
  // on an unusable geometry.
  ExactRaycaster(const Volume& volume, const TransferFunction& tf);

  // A camera.width() x camera.height() image: rgb = C + (1 - A) background, alpha = A.
  // Throws std::invalid_argument on a non-positive tolerance or a non-finite background.
  RgbaImage render(const RayCamera& camera, const ExactSettings& settings) const;

  // The ray from world `origin` along unit `direction`, t >= 0 (t in mm).
  ExactRadiance integrate(const Vec3& origin, const Vec3& direction,
                          const ExactSettings& settings) const;

 private:
  // One linear segment of the TF between consecutive nodes (colour and opacity nodes merged).
  struct TfSegment {
    double hu0, hu1;
    double opacity0, opacity1;
    Rgb colour0, colour1;
  };
  // The trilinear HU along the part of a ray inside one cell: p0 + p1 s + p2 s^2 + p3 s^3.
  struct Cubic {
    double p[4];
    double operator()(double s) const { return p[0] + s * (p[1] + s * (p[2] + s * p[3])); }
  };
  // Optical depth and premultiplied colour of one piece of ray.
  struct Piece {
    double depth = 0.0;
    double colour[3] = {0.0, 0.0, 0.0};
  };
  struct Accumulator {
    double colour[3] = {0.0, 0.0, 0.0};
    double transmittance = 1.0;
    void add(const Piece& piece);
  };
  struct Span {
    Vec3 origin, direction;  // index space; direction per world mm
    double enter = 0.0, exit = 0.0;
  };

  bool clipToBox(const Vec3& origin, const Vec3& direction, Span& span) const;
  void cellFaces(const Span& span, std::vector<double>& cuts) const;
  bool cellCubic(const Span& span, double t0, double t1, Cubic& cubic, double& lo,
                 double& hi) const;
  int monotoneCuts(const Cubic& cubic, double length, double cuts[4]) const;
  void nodeCuts(const Cubic& cubic, double s0, double s1, std::vector<double>& cuts) const;
  const TfSegment& segmentAt(double hu) const;
  void evaluate(const TfSegment& seg, double hu, double& tau, Rgb& colour) const;
  Piece gauss(const Cubic& cubic, const TfSegment& seg, double s0, double s1) const;
  void refine(const Cubic& cubic, const TfSegment& seg, double s0, double s1, const Piece& whole,
              double tolerance, int depth, Accumulator& acc) const;
  void compositeCell(const Cubic& cubic, double length, double tolerance, std::vector<double>& cuts,
                     Accumulator& acc) const;
  double extremeInCell(const Cubic& cubic, double length, bool maximum) const;

  const Volume& volume_;
  TransferFunction tf_;
  std::vector<double> nodes_;        // merged node HUs, ascending
  std::vector<TfSegment> segments_;  // nodes_.size() + 1: constant ends outside the nodes
};

}  // namespace cardio
