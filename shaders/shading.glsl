// Optional Phong shading (SHADING variant, off by default; not part of RENDERING.md's contract, SOFTRC has none):
// the normal is the HU gradient by central differences, taken on the fly in index space and
// carried to world space; a headlight along the ray, two-sided. Homogeneous regions (no
// gradient) keep their unshaded colour.
uniform vec4 lighting;  // ambient, diffuse, specular, specular power (vtkVolumeProperty's)

vec3 shade(vec3 colour, vec3 index, Ray ray) {
  vec3 g = 0.5 * vec3(sampleHu(index + vec3(1.0, 0.0, 0.0)) - sampleHu(index - vec3(1.0, 0.0, 0.0)),
                      sampleHu(index + vec3(0.0, 1.0, 0.0)) - sampleHu(index - vec3(0.0, 1.0, 0.0)),
                      sampleHu(index + vec3(0.0, 0.0, 1.0)) - sampleHu(index - vec3(0.0, 0.0, 1.0)));
  // d(HU)/d(world) = (d index / d world)^T d(HU)/d(index)
  vec3 gradient = transpose(mat3(worldToIndex)) * g;
  float magnitude = length(gradient);
  if (magnitude < 1e-3) return colour;
  float facing = abs(dot(gradient / magnitude, ray.directionWorld));
  return min(colour * (lighting.x + lighting.y * facing) + lighting.z * pow(facing, lighting.w),
             vec3(1.0));
}
