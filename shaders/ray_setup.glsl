// The pixel's ray (RENDERING.md, Geometry): from the unprojected near-plane point towards the
// far-plane point, parametrised by world distance t in mm, clipped to the volume box in index
// space, to the near plane (t >= 0), to the clipping planes and to the opaque depth.
uniform mat4 ndcToWorld;    // inverse of the composite projection matrix (W/H, -1, 1)
uniform mat4 worldToIndex;  // world mm -> continuous voxel index
uniform vec2 viewportOrigin;
uniform vec2 viewportSize;
uniform vec3 boxLow;   // index-space box: [0, n-1] (a one-voxel axis [-0.5, 0.5]), cropped
uniform vec3 boxHigh;
uniform int clipPlaneCount;
uniform vec4 clipPlanes[16];  // RaycastUniforms::kMaxClippingPlanes; world (n, d): dot(n, x) + d >= 0 kept
uniform sampler2D opaqueDepth;

struct Ray {
  vec3 origin;  // index space, at t = 0 (the near plane)
  vec3 direction;  // index-space displacement per world mm
  vec3 directionWorld;  // unit
  float tEnter;
  float tExit;
};

vec3 unproject(vec2 ndc, float z) {
  vec4 p = ndcToWorld * vec4(ndc, z, 1.0);
  return p.xyz / p.w;
}

vec2 pixelNdc(vec2 fragCoord) { return 2.0 * (fragCoord - viewportOrigin) / viewportSize - 1.0; }

// Slab test; a zero direction component becomes tiny so that the division stays finite.
vec2 intersectBox(vec3 origin, vec3 direction) {
  vec3 safe = mix(direction, vec3(1e-30), lessThan(abs(direction), vec3(1e-30)));
  vec3 t0 = (boxLow - origin) / safe;
  vec3 t1 = (boxHigh - origin) / safe;
  vec3 tNear = min(t0, t1);
  vec3 tFar = max(t0, t1);
  return vec2(max(max(tNear.x, tNear.y), tNear.z), min(min(tFar.x, tFar.y), tFar.z));
}

vec2 clipToPlanes(vec2 interval, vec3 originWorld, vec3 directionWorld) {
  for (int p = 0; p < clipPlaneCount; ++p) {
    float f0 = dot(clipPlanes[p].xyz, originWorld) + clipPlanes[p].w;
    float rate = dot(clipPlanes[p].xyz, directionWorld);
    if (rate == 0.0) {
      if (f0 < 0.0) interval.y = -1.0;
    } else if (rate > 0.0) {
      interval.x = max(interval.x, -f0 / rate);
    } else {
      interval.y = min(interval.y, -f0 / rate);
    }
  }
  return interval;
}

// Depth 1 is the cleared far plane: only drawn geometry cuts the ray.
float opaqueDistance(vec2 fragCoord, vec2 ndc, vec3 nearWorld, vec3 directionWorld) {
  // Normalised: the depth is the viewport's, the pixel grid may be a reduced one (nearest).
  float depth = texture(opaqueDepth, (fragCoord - viewportOrigin) / viewportSize).r;
  if (depth >= 1.0) return 3.4e38;
  return dot(unproject(ndc, 2.0 * depth - 1.0) - nearWorld, directionWorld);
}

Ray pixelRay(vec2 fragCoord) {
  vec2 ndc = pixelNdc(fragCoord);
  vec3 nearWorld = unproject(ndc, -1.0);
  vec3 directionWorld = normalize(unproject(ndc, 1.0) - nearWorld);
  Ray ray;
  ray.origin = (worldToIndex * vec4(nearWorld, 1.0)).xyz;
  ray.direction = mat3(worldToIndex) * directionWorld;
  ray.directionWorld = directionWorld;
  vec2 interval = intersectBox(ray.origin, ray.direction);
  interval.x = max(interval.x, 0.0);
  interval = clipToPlanes(interval, nearWorld, directionWorld);
  interval.y = min(interval.y, opaqueDistance(fragCoord, ndc, nearWorld, directionWorld));
  ray.tEnter = interval.x;
  ray.tExit = interval.y;
  return ray;
}

vec3 pointAt(Ray ray, float t) { return ray.origin + t * ray.direction; }
