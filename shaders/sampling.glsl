// Trilinear HU at a continuous voxel index (paper 3.2: trilinear interpolation). The int16
// volume is an R16_SNORM texture, so filtering runs on the native values: HU = texel * 32767.
// With TWO_PHASES defined (a 4D series between two phases, paper 3.7) the HU is blended in time:
// hu = mix(hu_k, hu_k+1, phaseWeight), volumeHu holding phase k and volumeHuNext phase k+1.
uniform sampler3D volumeHu;
uniform vec3 volumeDimensions;
#ifdef TWO_PHASES
uniform sampler3D volumeHuNext;
uniform float phaseWeight;

float sampleHu(vec3 index) {
  vec3 p = (index + 0.5) / volumeDimensions;
  return mix(texture(volumeHu, p).r, texture(volumeHuNext, p).r, phaseWeight) * 32767.0;
}
#else
float sampleHu(vec3 index) { return texture(volumeHu, (index + 0.5) / volumeDimensions).r * 32767.0; }
#endif
