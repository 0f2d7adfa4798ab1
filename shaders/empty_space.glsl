// Empty-space skipping (RENDERING.md): one texel per block of blockSize^3 voxels, 1 where the
// transfer function makes the block's whole HU range (apron included) invisible.
uniform sampler3D emptyBlocks;
uniform vec3 blockCount;
uniform float blockSize;

// World t where the ray leaves the block holding pointAt(ray, t) (at least t), and 1 if that
// block is empty, else 0. Every point in between lies in the block.
vec2 blockExit(Ray ray, float t) {
  vec3 block = clamp(floor(pointAt(ray, t) / blockSize), vec3(0.0), blockCount - 1.0);
  float empty = texelFetch(emptyBlocks, ivec3(block), 0).r;
  vec3 safe = mix(ray.direction, vec3(1e-30), lessThan(abs(ray.direction), vec3(1e-30)));
  vec3 t0 = (block * blockSize - ray.origin) / safe;
  vec3 t1 = ((block + 1.0) * blockSize - ray.origin) / safe;
  vec3 tFar = max(t0, t1);
  return vec2(max(t, min(min(tFar.x, tFar.y), tFar.z)), empty);
}
