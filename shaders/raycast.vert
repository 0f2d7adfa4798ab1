// Full-screen quad (vtkOpenGLQuadHelper's attributes): every pixel of the viewport gets a ray.
#include "common.glsl"
in vec4 ndCoordIn;
in vec2 texCoordIn;
void main() {
  // Both attributes carry the same corners; reading both keeps them active for the helper.
  gl_Position = vec4(0.5 * (ndCoordIn.xy + (2.0 * texCoordIn - 1.0)), 0.0, 1.0);
}
