// Full-screen quad for the reslice (vtkOpenGLQuadHelper's attributes): one fragment per pixel.
#include "common.glsl"
in vec4 ndCoordIn;
in vec2 texCoordIn;
void main() {
  // Both attributes carry the same corners; reading both keeps them active for the helper.
  gl_Position = vec4(0.5 * (ndCoordIn.xy + (2.0 * texCoordIn - 1.0)), 0.0, 1.0);
}
