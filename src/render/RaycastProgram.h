#pragma once
// HWRC's GLSL program: shaders/raycast.vert + a fragment shader joined by ShaderLibrary, with
// variant #defines after its #version line, compiled through the render window's
// vtkOpenGLShaderCache and drawn as a full-screen vtkOpenGLQuadHelper. A GL older than 3.3 or a
// failed compile is reported (and not retried every frame), never drawn.
#include <map>
#include <memory>
#include <string>

class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkWindow;

namespace cardio {

class RaycastProgram {
 public:
  // `fragment`: a fragment shader of shaders/ using raycast.frag's uniforms. Throws
  // std::runtime_error when it is not there.
  explicit RaycastProgram(const std::string& fragment = "raycast.frag");
  ~RaycastProgram();

  // Makes the variant of `defines` ("#define NAME VALUE" lines) current, compiling it for
  // `window` (whose context is current) the first time; "" when ready, else why not.
  std::string prepare(vtkOpenGLRenderWindow* window, const std::string& defines);
  // Binds the current variant; null if it is not ready.
  vtkShaderProgram* bind(vtkOpenGLRenderWindow* window);
  void draw();
  void release(vtkWindow* window);
  // Programs compiled so far (one per variant and window): uniforms never add one.
  int compileCount() const { return compileCount_; }

 private:
  struct Variant {
    std::unique_ptr<vtkOpenGLQuadHelper> quad;
    std::string failure;
  };
  static std::string glVersionProblem(vtkOpenGLRenderWindow* window);
  std::string withDefines(const std::string& defines) const;
  void compile(vtkOpenGLRenderWindow* window, const std::string& defines, Variant& variant);

  std::string vertexSource_, fragmentSource_;
  std::map<std::string, Variant> variants_;
  Variant* current_ = nullptr;
  vtkOpenGLRenderWindow* window_ = nullptr;
  int compileCount_ = 0;
};

}  // namespace cardio
