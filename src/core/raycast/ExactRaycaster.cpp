#include "core/raycast/ExactRaycaster.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

namespace cardio {

namespace {

// 3-point Gauss-Legendre collocation on [0, 1] (the 3-stage Gauss Runge-Kutta tableau): nodes
// kNode, weights kWeight, and kA[i][j] = integral from 0 to kNode[i] of the Lagrange basis
// through the nodes, so that the optical depth up to each node is known to the same order.
const double kR15 = std::sqrt(15.0);
const double kNode[3] = {0.5 - kR15 / 10, 0.5, 0.5 + kR15 / 10};
const double kWeight[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
const double kA[3][3] = {{5.0 / 36, 2.0 / 9 - kR15 / 15, 5.0 / 36 - kR15 / 30},
                         {5.0 / 36 + kR15 / 24, 2.0 / 9, 5.0 / 36 - kR15 / 24},
                         {5.0 / 36 + kR15 / 30, 2.0 / 9 + kR15 / 15, 5.0 / 36}};
constexpr int kMaxDepth = 30;  // halvings of one piece: 2^-30 of a cell, never reached in practice

double alphaOf(double depth) { return -std::expm1(-depth); }

// Real roots of a + b s + c s^2 in (0, length), ascending, appended to out[n...]; returns n.
int quadraticRoots(double a, double b, double c, double length, double* out, int n) {
  double r[2];
  int found = 0;
  if (c == 0.0) {
    if (b != 0.0) r[found++] = -a / b;
  } else {
    const double disc = b * b - 4 * a * c;
    if (disc >= 0) {
      // The cancellation-free form of the two roots.
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      r[found++] = q / c;
      if (q != 0.0) r[found++] = a / q;
    }
  }
  if (found == 2 && r[0] > r[1]) std::swap(r[0], r[1]);
  for (int i = 0; i < found; ++i)
    if (r[i] > 0.0 && r[i] < length) out[n++] = r[i];
  return n;
}

}  // namespace

void ExactRaycaster::Accumulator::add(const Piece& piece) {
  for (int ch = 0; ch < 3; ++ch) colour[ch] += transmittance * piece.colour[ch];
  transmittance *= std::exp(-piece.depth);
}

ExactRaycaster::ExactRaycaster(const Volume& volume, const TransferFunction& tf)
    : volume_(volume), tf_(tf) {
  volume.geometry().validate("exact raycaster volume");
  for (const auto& n : tf.colorNodes()) nodes_.push_back(n.hu);
  for (const auto& n : tf.opacityNodes()) nodes_.push_back(n.hu);
  std::sort(nodes_.begin(), nodes_.end());
  nodes_.erase(std::unique(nodes_.begin(), nodes_.end()), nodes_.end());
  // Between consecutive merged nodes both colour and opacity are one linear piece of the TF,
  // so their values at the two nodes describe it exactly; outside the nodes they are constant.
  auto segment = [&](double lo, double hi) {
    return TfSegment{lo, hi, tf.opacity(lo), tf.opacity(hi), tf.color(lo), tf.color(hi)};
  };
  if (nodes_.empty()) {
    segments_.push_back(segment(0.0, 0.0));
    return;
  }
  segments_.push_back(segment(nodes_.front(), nodes_.front()));
  for (std::size_t i = 1; i < nodes_.size(); ++i)
    segments_.push_back(segment(nodes_[i - 1], nodes_[i]));
  segments_.push_back(segment(nodes_.back(), nodes_.back()));
}

const ExactRaycaster::TfSegment& ExactRaycaster::segmentAt(double hu) const {
  return segments_[std::upper_bound(nodes_.begin(), nodes_.end(), hu) - nodes_.begin()];
}

void ExactRaycaster::evaluate(const TfSegment& seg, double hu, double& tau, Rgb& colour) const {
  const double w =
      seg.hu1 > seg.hu0 ? std::clamp((hu - seg.hu0) / (seg.hu1 - seg.hu0), 0.0, 1.0) : 0.0;
  const double opacity = seg.opacity0 + w * (seg.opacity1 - seg.opacity0);
  tau = -std::log1p(-opacity) / tf_.unitDistanceMm();
  for (int ch = 0; ch < 3; ++ch)
    colour[ch] = seg.colour0[ch] + w * (seg.colour1[ch] - seg.colour0[ch]);
}

// Own slab test in index space against the box of voxel centres [0, n - 1], from t = 0 on; an
// axis of one voxel spans [-0.5, 0.5] (a single slice is a slab one spacing thick, RENDERING.md).
bool ExactRaycaster::clipToBox(const Vec3& origin, const Vec3& direction, Span& span) const {
  const VolumeGeometry& g = volume_.geometry();
  span.origin = g.worldToVoxel(origin);
  for (int a = 0; a < 3; ++a) {
    double d = 0.0;
    for (int r = 0; r < 3; ++r) d += g.direction[r][a] * direction[r];
    span.direction[a] = d / g.spacing[a];
  }
  double enter = 0.0, exit = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const bool slice = g.dimensions[a] == 1;
    const double lo = slice ? -0.5 : 0.0, hi = slice ? 0.5 : g.dimensions[a] - 1.0;
    const double o = span.origin[a], d = span.direction[a];
    if (d == 0.0) {
      if (o < lo || o > hi) return false;
      continue;
    }
    const double t0 = (lo - o) / d, t1 = (hi - o) / d;
    enter = std::max(enter, std::min(t0, t1));
    exit = std::min(exit, std::max(t0, t1));
  }
  span.enter = enter;
  span.exit = exit;
  return exit > enter;
}

// Every t in (enter, exit) where the ray crosses an integer index plane (a cell face), plus the
// ends, ascending.
void ExactRaycaster::cellFaces(const Span& span, std::vector<double>& cuts) const {
  cuts.clear();
  cuts.push_back(span.enter);
  for (int a = 0; a < 3; ++a) {
    const double d = span.direction[a];
    if (d == 0.0) continue;
    const double x0 = span.origin[a] + d * span.enter, x1 = span.origin[a] + d * span.exit;
    for (double k = std::ceil(std::min(x0, x1)); k <= std::floor(std::max(x0, x1)); k += 1.0) {
      const double t = (k - span.origin[a]) / d;
      if (t > span.enter && t < span.exit) cuts.push_back(t);
    }
  }
  cuts.push_back(span.exit);
  std::sort(cuts.begin(), cuts.end());
}

// The trilinear HU on [t0, t1] (inside one cell) as a cubic in s = t - t0, and the range of the
// cell's eight corners, which bounds it (trilinear weights are convex). False for an empty piece.
bool ExactRaycaster::cellCubic(const Span& span, double t0, double t1, Cubic& cubic, double& lo,
                               double& hi) const {
  if (!(t1 > t0)) return false;
  const auto& n = volume_.dimensions();
  const double tm = 0.5 * (t0 + t1);
  int base[3], next[3];
  double start[3];
  for (int a = 0; a < 3; ++a) {
    const double x = span.origin[a] + span.direction[a] * tm;
    base[a] = std::clamp(static_cast<int>(std::floor(x)), 0, std::max(n[a] - 2, 0));
    next[a] = std::min(base[a] + 1, n[a] - 1);
    start[a] = span.origin[a] + span.direction[a] * t0 - base[a];
  }
  auto corner = [&](int i, int j, int k) {
    return static_cast<double>(
        volume_.at(i ? next[0] : base[0], j ? next[1] : base[1], k ? next[2] : base[2]));
  };
  const double c000 = corner(0, 0, 0), c100 = corner(1, 0, 0), c010 = corner(0, 1, 0),
               c001 = corner(0, 0, 1), c110 = corner(1, 1, 0), c101 = corner(1, 0, 1),
               c011 = corner(0, 1, 1), c111 = corner(1, 1, 1);
  lo = std::min({c000, c100, c010, c001, c110, c101, c011, c111});
  hi = std::max({c000, c100, c010, c001, c110, c101, c011, c111});
  // f = a + b x + c y + d z + e xy + g xz + h yz + k xyz with x = X + s u etc.
  const double b = c100 - c000, c = c010 - c000, d = c001 - c000;
  const double e = c110 - c100 - c010 + c000, g = c101 - c100 - c001 + c000,
               h = c011 - c010 - c001 + c000;
  const double k = c111 - c110 - c101 - c011 + c100 + c010 + c001 - c000;
  const double X = start[0], Y = start[1], Z = start[2];
  const double u = span.direction[0], v = span.direction[1], w = span.direction[2];
  cubic.p[0] = c000 + b * X + c * Y + d * Z + e * X * Y + g * X * Z + h * Y * Z + k * X * Y * Z;
  cubic.p[1] = b * u + c * v + d * w + e * (X * v + Y * u) + g * (X * w + Z * u) +
               h * (Y * w + Z * v) + k * (u * Y * Z + X * v * Z + X * Y * w);
  cubic.p[2] = e * u * v + g * u * w + h * v * w + k * (u * v * Z + u * Y * w + X * v * w);
  cubic.p[3] = k * u * v * w;
  return true;
}

// 0, the cubic's turning points in (0, length) and length: between them it is monotone.
int ExactRaycaster::monotoneCuts(const Cubic& f, double length, double cuts[4]) const {
  cuts[0] = 0.0;
  const int n = quadraticRoots(f.p[1], 2 * f.p[2], 3 * f.p[3], length, cuts, 1);
  cuts[n] = length;
  return n + 1;
}

// Where the cubic, monotone on [s0, s1], crosses a TF node strictly inside its range, by
// bisection to the last representable bit.
void ExactRaycaster::nodeCuts(const Cubic& f, double s0, double s1,
                              std::vector<double>& cuts) const {
  const double f0 = f(s0), f1 = f(s1);
  const bool rising = f1 >= f0;
  const auto first = std::upper_bound(nodes_.begin(), nodes_.end(), std::min(f0, f1));
  const auto last = std::lower_bound(nodes_.begin(), nodes_.end(), std::max(f0, f1));
  const std::size_t begin = cuts.size();
  for (auto node = first; node < last; ++node) {
    double lo = s0, hi = s1;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (!(mid > lo && mid < hi)) break;
      ((f(mid) < *node) == rising ? lo : hi) = mid;
    }
    cuts.push_back(0.5 * (lo + hi));
  }
  if (!rising) std::reverse(cuts.begin() + begin, cuts.end());
}

ExactRaycaster::Piece ExactRaycaster::gauss(const Cubic& f, const TfSegment& seg, double s0,
                                            double s1) const {
  const double length = s1 - s0;
  double tau[3];
  Rgb colour[3];
  for (int i = 0; i < 3; ++i) evaluate(seg, f(s0 + kNode[i] * length), tau[i], colour[i]);
  Piece piece;
  for (int i = 0; i < 3; ++i) {
    piece.depth += length * kWeight[i] * tau[i];
    const double before = length * (kA[i][0] * tau[0] + kA[i][1] * tau[1] + kA[i][2] * tau[2]);
    const double weight = length * kWeight[i] * tau[i] * std::exp(-before);
    for (int ch = 0; ch < 3; ++ch) piece.colour[ch] += weight * colour[i][ch];
  }
  return piece;
}

// Halves [s0, s1] until the two halves, composited, differ from `whole` by less than the
// tolerance in opacity and in every premultiplied colour channel; adds the halves.
void ExactRaycaster::refine(const Cubic& f, const TfSegment& seg, double s0, double s1,
                            const Piece& whole, double tolerance, int depth,
                            Accumulator& acc) const {
  const double mid = 0.5 * (s0 + s1);
  const Piece front = gauss(f, seg, s0, mid), back = gauss(f, seg, mid, s1);
  const double through = std::exp(-front.depth);
  bool converged = std::abs(alphaOf(front.depth + back.depth) - alphaOf(whole.depth)) < tolerance;
  for (int ch = 0; ch < 3; ++ch)
    converged = converged && std::abs(front.colour[ch] + through * back.colour[ch] -
                                      whole.colour[ch]) < tolerance;
  if (converged || depth >= kMaxDepth) {
    acc.add(front);
    acc.add(back);
    return;
  }
  refine(f, seg, s0, mid, front, tolerance, depth + 1, acc);
  refine(f, seg, mid, s1, back, tolerance, depth + 1, acc);
}

// One cell: cut at turning points and TF-node crossings, then integrate each visible piece.
void ExactRaycaster::compositeCell(const Cubic& f, double length, double tolerance,
                                   std::vector<double>& cuts, Accumulator& acc) const {
  double monotone[4];
  const int count = monotoneCuts(f, length, monotone);
  cuts.clear();
  for (int m = 0; m + 1 < count; ++m) {
    cuts.push_back(monotone[m]);
    nodeCuts(f, monotone[m], monotone[m + 1], cuts);
  }
  cuts.push_back(length);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double s0 = cuts[i], s1 = cuts[i + 1];
    if (!(s1 > s0)) continue;
    const TfSegment& seg = segmentAt(f(0.5 * (s0 + s1)));
    // HU is monotone on the piece and inside one TF segment, where opacity is linear in HU: zero
    // at both ends of the segment means zero on the whole piece.
    if (seg.opacity0 == 0.0 && seg.opacity1 == 0.0) continue;
    refine(f, seg, s0, s1, gauss(f, seg, s0, s1), tolerance, 0, acc);
  }
}

// Largest (smallest) value of the cubic on [0, length]: at an end or a turning point.
double ExactRaycaster::extremeInCell(const Cubic& f, double length, bool maximum) const {
  double points[4];
  const int count = monotoneCuts(f, length, points);
  double best = f(points[0]);
  for (int i = 1; i < count; ++i)
    best = maximum ? std::max(best, f(points[i])) : std::min(best, f(points[i]));
  return best;
}

ExactRadiance ExactRaycaster::integrate(const Vec3& origin, const Vec3& direction,
                                        const ExactSettings& settings) const {
  ExactRadiance out;
  Span span;
  if (!clipToBox(origin, direction, span)) return out;
  out.hit = true;
  std::vector<double> faces, cuts;
  cellFaces(span, faces);
  const bool composite = settings.blend == ExactBlend::Composite;
  const bool maximum = settings.blend == ExactBlend::Mip;
  Accumulator acc;
  double extreme =
      maximum ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  Cubic f;
  double lo, hi;
  for (std::size_t i = 0; i + 1 < faces.size(); ++i) {
    if (!cellCubic(span, faces[i], faces[i + 1], f, lo, hi)) continue;
    const double length = faces[i + 1] - faces[i];
    if (composite) {
      if (tf_.maxOpacity(lo, hi) > 0.0) compositeCell(f, length, settings.tolerance, cuts, acc);
    } else if (maximum ? hi > extreme : lo < extreme) {
      const double e = extremeInCell(f, length, maximum);
      extreme = maximum ? std::max(extreme, e) : std::min(extreme, e);
    }
  }
  if (composite) {
    for (int ch = 0; ch < 3; ++ch) out.colour[ch] = acc.colour[ch];
    out.alpha = 1.0 - acc.transmittance;
  } else if (std::isfinite(extreme)) {
    out.alpha = tf_.opacity(extreme);
    const Rgb c = tf_.color(extreme);
    for (int ch = 0; ch < 3; ++ch) out.colour[ch] = c[ch] * out.alpha;
  }
  return out;
}

RgbaImage ExactRaycaster::render(const RayCamera& camera, const ExactSettings& settings) const {
  if (!(settings.tolerance > 0.0) || !std::isfinite(settings.tolerance))
    throw std::invalid_argument("exact raycaster: tolerance must be positive");
  for (double c : settings.background)
    if (!std::isfinite(c)) throw std::invalid_argument("exact raycaster: background is not finite");
  const int W = camera.width(), H = camera.height();
  RgbaImage image(W, H);
  const RayCamera::Matrix4& m = camera.inverseProjection();
  // RENDERING.md's pixel rays: from the unprojected near-plane point towards the far-plane one.
  auto unproject = [&](double x, double y, double z) {
    const double in[4] = {x, y, z, 1.0};
    double out[4];
    for (int r = 0; r < 4; ++r)
      out[r] =
          m[4 * r] * in[0] + m[4 * r + 1] * in[1] + m[4 * r + 2] * in[2] + m[4 * r + 3] * in[3];
    return Vec3{out[0] / out[3], out[1] / out[3], out[2] / out[3]};
  };
  auto shade = [&](int px, int py) {
    const double x = 2.0 * (px + 0.5) / W - 1.0, y = 2.0 * (py + 0.5) / H - 1.0;
    const Vec3 nearPoint = unproject(x, y, -1.0), farPoint = unproject(x, y, 1.0);
    Vec3 d{farPoint[0] - nearPoint[0], farPoint[1] - nearPoint[1], farPoint[2] - nearPoint[2]};
    const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (double& c : d) c /= norm;
    const ExactRadiance r = integrate(nearPoint, d, settings);
    float* out = image.pixel(px, py);
    for (int ch = 0; ch < 3; ++ch)
      out[ch] = static_cast<float>(r.colour[ch] + (1.0 - r.alpha) * settings.background[ch]);
    out[3] = static_cast<float>(r.alpha);
  };
  std::atomic<int> nextRow{0};
  auto worker = [&] {
    for (int py = nextRow++; py < H; py = nextRow++)
      for (int px = 0; px < W; ++px) shade(px, py);
  };
  int threads = settings.threads > 0 ? settings.threads
                                     : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, H);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  return image;
}

}  // namespace cardio
