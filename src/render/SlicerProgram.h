#pragma once
// 3DTM's GLSL program: shaders/slicer.vert + slicer.frag (joined by ShaderLibrary), compiled
// once per window through its vtkOpenGLShaderCache, and the vertex buffer the slice triangles of
// each frame go into. A GL older than 3.3 or a failed compile is reported once, never drawn.
#include <vtkNew.h>

#include <string>
#include <vector>

class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkShaderProgram;
class vtkWindow;

namespace cardio {

class SlicerProgram {
 public:
  SlicerProgram();
  ~SlicerProgram();

  // Compiles for `window` (whose context is current) the first time; "" when ready, else why not.
  std::string prepare(vtkOpenGLRenderWindow* window);
  // Binds the program; null if it is not ready.
  vtkShaderProgram* bind(vtkOpenGLRenderWindow* window);
  // Draws `triangles` (x, y, z per vertex, in world mm) with the bound program, in their order.
  void draw(const std::vector<float>& triangles);
  void release(vtkWindow* window);

 private:
  std::string vertexSource_, fragmentSource_;
  vtkShaderProgram* program_ = nullptr;  // owned by the window's shader cache
  vtkOpenGLRenderWindow* window_ = nullptr;
  std::string failure_;
  vtkNew<vtkOpenGLVertexArrayObject> vertexArray_;
  vtkNew<vtkOpenGLBufferObject> vertices_;
  bool attributesBound_ = false;
};

}  // namespace cardio
