// Trilinear HU at a continuous voxel index (paper 3.2: trilinear interpolation). The int16
// volume is an R16_SNORM texture, so filtering runs on the native values: HU = texel * 32767.
uniform sampler3D volumeHu;
uniform vec3 volumeDimensions;

float sampleHu(vec3 index) { return texture(volumeHu, (index + 0.5) / volumeDimensions).r * 32767.0; }
