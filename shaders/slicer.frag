// 3DTM (paper ref. [23]): one fragment per pixel per view-aligned slice, blended back to front
// with (ONE, ONE_MINUS_SRC_ALPHA). A fragment is the pre-integrated slab from its slice to the
// next one along its own view ray, of length d / cos(ray, slice normal): the same transfer
// function and the same opacity correction as the raycasters (RENDERING.md, Sampling). The ray
// (box, near plane, clipping planes, opaque depth) comes from ray_setup.glsl, so the slab is cut
// at the ray's exit and the first slab inside also covers the piece from the ray's entry.
#include "common.glsl"
#include "ray_setup.glsl"
#include "cropping.glsl"
#include "sampling.glsl"
#include "transfer_function.glsl"
#include "compositing.glsl"

in vec3 slicePoint;
uniform vec3 viewDirection;  // unit slice normal, pointing away from the camera
uniform vec3 sliceOrigin;    // the camera position: planes lie at dot(x - it, view) = k d
uniform float sliceDistanceMm;
uniform int boxFaces;  // 1 while the box's faces are drawn instead of slices

out vec4 fragOutput0;

// The plane coordinate k (in slice distances) of the ray's point at t.
float planeCoordinate(vec3 nearWorld, Ray ray, float t) {
  return dot(nearWorld + t * ray.directionWorld - sliceOrigin, viewDirection) / sliceDistanceMm;
}

// A ray whose whole interval lies between two planes meets no slice: its exit face fragment
// (the far one of its two box faces) adds the interval in one segment.
vec4 betweenPlanes(Ray ray, vec3 nearWorld, float t) {
  if (t < 0.5 * (ray.tEnter + ray.tExit)) discard;  // the entry face
  if (ceil(planeCoordinate(nearWorld, ray, ray.tEnter)) <
      planeCoordinate(nearWorld, ray, ray.tExit))
    discard;
  return segmentContribution(sampleHu(pointAt(ray, ray.tEnter)), sampleHu(pointAt(ray, ray.tExit)),
                             ray.tExit - ray.tEnter);
}

void main() {
  Ray ray = pixelRay(gl_FragCoord.xy);
  if (!(ray.tExit > ray.tEnter)) discard;
  // The mapper allows only croppings that keep one box of regions: at most one piece per ray.
  vec2 pieces[MAX_CROPPED_PIECES];
  if (croppedIntervals(ray, pieces) == 0) discard;
  ray.tEnter = pieces[0].x;
  ray.tExit = pieces[0].y;
  vec3 nearWorld = unproject(pixelNdc(gl_FragCoord.xy), -1.0);
  float t = dot(slicePoint - nearWorld, ray.directionWorld);
  if (boxFaces == 1) {
    vec4 segment = betweenPlanes(ray, nearWorld, t);
    if (segment.a == 0.0) discard;
    fragOutput0 = segment;
    return;
  }
  // Slices before the entry (near plane, clipping planes) or past the exit add nothing.
  if (t < ray.tEnter || t >= ray.tExit) discard;
  float slab = sliceDistanceMm / dot(ray.directionWorld, viewDirection);
  float tBack = min(t + slab, ray.tExit);
  float huFront = sampleHu(pointAt(ray, t));
  vec4 pixel = segmentContribution(huFront, sampleHu(pointAt(ray, tBack)), tBack - t);
  if (t - slab < ray.tEnter && t > ray.tEnter) {
    // No slice fragment lies in front on this ray: this one also adds the piece from the entry.
    vec4 entry = segmentContribution(sampleHu(pointAt(ray, ray.tEnter)), huFront, t - ray.tEnter);
    compositeFrontToBack(entry, pixel);
    pixel = entry;
  }
  if (pixel.a == 0.0) discard;  // nothing seen: the background stays exactly as it is
  fragOutput0 = pixel;
}
