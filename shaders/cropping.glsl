// VTK's cropping regions (vtkVolumeMapper's CroppingRegionPlanes and CroppingRegionFlags), as
// core/CroppingRegions computes them: two planes per data axis (data coordinates: origin +
// direction * spacing * index, before the prop's matrix) cut space into 27 regions; region
// (rx, ry, rz) is kept when bit rx + 3 ry + 9 rz of croppingFlags is set. The ray is cut at every
// plane it crosses and each piece, decided by its midpoint, is kept or dropped whole, so region
// boundaries are exact (docs/RENDERING.md, Cropping).
uniform bool croppingEnabled;
uniform int croppingFlags;
uniform vec3 croppingLow;  // the lower plane of each data axis
uniform vec3 croppingHigh;
uniform mat4 indexToData;  // continuous voxel index -> data coordinates

#define MAX_CROPPED_PIECES 4  // 6 planes cut a line into 7 pieces, at most 4 of them kept apart

int croppingRegion(vec3 data) {
  ivec3 r = ivec3(greaterThanEqual(data, croppingLow)) + ivec3(greaterThan(data, croppingHigh));
  return r.x + 3 * r.y + 9 * r.z;
}

// The kept pieces of [ray.tEnter, ray.tExit] in order, adjacent ones merged; returns how many.
int croppedIntervals(Ray ray, out vec2 pieces[MAX_CROPPED_PIECES]) {
  if (!croppingEnabled) {
    pieces[0] = vec2(ray.tEnter, ray.tExit);
    return 1;
  }
  vec3 origin = (indexToData * vec4(ray.origin, 1.0)).xyz;
  vec3 direction = mat3(indexToData) * ray.direction;
  float cuts[8];
  int n = 0;
  cuts[n++] = ray.tEnter;
  for (int a = 0; a < 3; ++a) {
    if (direction[a] == 0.0) continue;
    float t0 = (croppingLow[a] - origin[a]) / direction[a];
    float t1 = (croppingHigh[a] - origin[a]) / direction[a];
    if (t0 > ray.tEnter && t0 < ray.tExit) cuts[n++] = t0;
    if (t1 > ray.tEnter && t1 < ray.tExit) cuts[n++] = t1;
  }
  cuts[n++] = ray.tExit;
  for (int i = 2; i < n - 1; ++i) {  // insertion sort of the inner cuts
    float c = cuts[i];
    int k = i - 1;
    while (k >= 1 && cuts[k] > c) {
      cuts[k + 1] = cuts[k];
      --k;
    }
    cuts[k + 1] = c;
  }
  int count = 0;
  for (int i = 0; i + 1 < n; ++i) {
    if (!(cuts[i + 1] > cuts[i])) continue;
    vec3 mid = origin + 0.5 * (cuts[i] + cuts[i + 1]) * direction;
    if (((croppingFlags >> croppingRegion(mid)) & 1) == 0) continue;
    if (count > 0 && pieces[count - 1].y == cuts[i])
      pieces[count - 1].y = cuts[i + 1];
    else
      pieces[count++] = vec2(cuts[i], cuts[i + 1]);
  }
  return count;
}
