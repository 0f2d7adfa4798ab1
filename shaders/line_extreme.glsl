// The exact largest (MIP) or smallest (MinIP) value of the field along a segment: the walk of
// core/mpr/LineExtreme.h in float (docs/MPR.md, "Exact MIP and MinIP"). Inside one cell the
// trilinear field along a line is a cubic in its parameter; its extremes lie on the cell's
// faces, at the segment's ends, or where the cubic's derivative vanishes. The walk visits the
// cells in order (a DDA over the voxel planes, 0 and n - 1 included: beyond them the index is
// clamped) and takes the field there. Nearest voxel: every voxel whose region the segment meets.
// Voxels are read with texelFetch and decoded exactly (round(texel * 32767) is the stored int16).
// Uses the including program's volumeHu and volumeDimensions, and with TWO_PHASES volumeHuNext
// and phaseWeight (the voxels blended in time, which blends the fields).

float exactVoxel(sampler3D volume, ivec3 i) { return round(texelFetch(volume, i, 0).r * 32767.0); }

float fieldVoxel(ivec3 i) {
#ifdef TWO_PHASES
  return mix(exactVoxel(volumeHu, i), exactVoxel(volumeHuNext, i), phaseWeight);
#else
  return exactVoxel(volumeHu, i);
#endif
}

void keepExtreme(inout float best, float v, bool maximum) {
  best = maximum ? max(best, v) : min(best, v);
}

// The piece [ta, tb] of p0 + t d inside one cell (or one voxel's region).
void pieceExtreme(vec3 p0, vec3 d, float ta, float tb, bool maximum, bool nearest,
                  inout float best) {
  ivec3 last = ivec3(volumeDimensions) - 1;
  vec3 x = p0 + 0.5 * (ta + tb) * d;
  if (nearest) {
    keepExtreme(best, fieldVoxel(clamp(ivec3(floor(x + 0.5)), ivec3(0), last)), maximum);
    return;
  }
  vec3 c = clamp(x, vec3(0.0), vec3(last));
  ivec3 lo = min(ivec3(c), max(last - 1, ivec3(0)));
  ivec3 hi = min(lo + 1, last);
  bvec3 clamped = bvec3(x.x < 0.0 || x.x > float(last.x) || last.x == 0,
                        x.y < 0.0 || x.y > float(last.y) || last.y == 0,
                        x.z < 0.0 || x.z > float(last.z) || last.z == 0);
  vec3 u0 = mix(p0 + ta * d - vec3(lo), c - vec3(lo), clamped);
  vec3 du = mix(d, vec3(0.0), clamped);
  float c000 = fieldVoxel(lo), c100 = fieldVoxel(ivec3(hi.x, lo.y, lo.z));
  float c010 = fieldVoxel(ivec3(lo.x, hi.y, lo.z)), c110 = fieldVoxel(ivec3(hi.x, hi.y, lo.z));
  float c001 = fieldVoxel(ivec3(lo.x, lo.y, hi.z)), c101 = fieldVoxel(ivec3(hi.x, lo.y, hi.z));
  float c011 = fieldVoxel(ivec3(lo.x, hi.y, hi.z)), c111 = fieldVoxel(hi);
  // The field inside a cell lies between its corners' extremes: a cell that cannot beat the
  // best so far is passed over (no result changes, only the work).
  vec4 low = vec4(c000, c100, c010, c110), high = vec4(c001, c101, c011, c111);
  vec4 most4 = maximum ? max(low, high) : min(low, high);
  float most = maximum ? max(max(most4.x, most4.y), max(most4.z, most4.w))
                       : min(min(most4.x, most4.y), min(most4.z, most4.w));
  if (maximum ? most <= best : most >= best) return;
  float len = tb - ta;
  // f'(s) = A s^2 + B s + C from f = k0 + k1 u + k2 v + k3 w + k4 uv + k5 uw + k6 vw + k7 uvw.
  float k1 = c100 - c000, k2 = c010 - c000, k3 = c001 - c000;
  float k4 = c110 - c100 - c010 + c000, k5 = c101 - c100 - c001 + c000;
  float k6 = c011 - c010 - c001 + c000;
  float k7 = c111 - c110 - c101 - c011 + c100 + c010 + c001 - c000;
  vec3 q = u0, r = du;
  float A = 3.0 * k7 * r.x * r.y * r.z;
  float B = 2.0 * (k4 * r.x * r.y + k5 * r.x * r.z + k6 * r.y * r.z +
                   k7 * (r.x * r.y * q.z + r.x * r.z * q.y + r.y * r.z * q.x));
  float C = k1 * r.x + k2 * r.y + k3 * r.z + k4 * (q.x * r.y + q.y * r.x) +
            k5 * (q.x * r.z + q.z * r.x) + k6 * (q.y * r.z + q.z * r.y) +
            k7 * (r.x * q.y * q.z + r.y * q.x * q.z + r.z * q.x * q.y);
  // The piece's ends and up to two stationary points inside it.
  float s[4] = float[4](0.0, len, -1.0, -1.0);
  if (A == 0.0) {
    if (B != 0.0) s[2] = -C / B;
  } else {
    float disc = B * B - 4.0 * A * C;
    if (disc >= 0.0) {
      float h = -0.5 * (B + (B < 0.0 ? -sqrt(disc) : sqrt(disc)));  // no cancellation
      s[2] = h / A;
      if (h != 0.0) s[3] = C / h;
    }
  }
  for (int k = 0; k < 4; ++k) {
    if (k >= 2 && !(s[k] > 0.0 && s[k] < len)) continue;
    vec3 f = u0 + du * s[k];
    float c00 = mix(c000, c100, f.x), c10 = mix(c010, c110, f.x);
    float c01 = mix(c001, c101, f.x), c11 = mix(c011, c111, f.x);
    keepExtreme(best, mix(mix(c00, c10, f.y), mix(c01, c11, f.y), f.z), maximum);
  }
}

// The next plane m + offset (m = 0 .. planes) that p0 + t d crosses, as t; 3.4e38 when none.
float planeCrossing(float p0, float d, int m, int planes, float offset) {
  return (d == 0.0 || m < 0 || m > planes) ? 3.4e38 : (float(m) + offset - p0) / d;
}

// The extreme over t in [t0, t1] (t0 <= t1): the segment should lie within the volume.
float lineExtreme(vec3 p0, vec3 d, float t0, float t1, bool maximum, bool nearest) {
  float best = maximum ? -3.4e38 : 3.4e38;
  float offset = nearest ? 0.5 : 0.0;
  ivec3 planes = ivec3(volumeDimensions) - (nearest ? 2 : 1);
  ivec3 dir = ivec3(sign(d));
  vec3 x = p0 + t0 * d - offset;
  ivec3 m;
  vec3 next;
  for (int a = 0; a < 3; ++a) {
    m[a] = dir[a] > 0 ? max(int(floor(x[a])) + 1, 0) : min(int(ceil(x[a])) - 1, planes[a]);
    next[a] = planeCrossing(p0[a], d[a], m[a], planes[a], offset);
  }
  float t = t0;
  for (;;) {
    float tn = min(t1, min(next.x, min(next.y, next.z)));
    if (tn > t || t1 == t0) pieceExtreme(p0, d, t, max(tn, t), maximum, nearest, best);
    if (!(tn < t1)) break;
    for (int a = 0; a < 3; ++a)
      if (next[a] <= tn) {
        m[a] += dir[a];
        next[a] = planeCrossing(p0[a], d[a], m[a], planes[a], offset);
      }
    t = max(t, tn);
  }
  return best;
}
