#pragma once
// Replays an InputScript (view --script) through the window's own GLFW callbacks, the functions
// a user's input reaches, one step a frame: a click is a move, a press and a release on three
// frames; a drag its press, STEPS moves and the release; a double click both clicks in one frame
// (as a fast user's reach one poll); waits are real time. The cursor the callbacks see is the
// script's, and ImGui is given the same cursor and buttons each frame (ImGui 1.86 has no input
// event queue: io.MousePos and io.MouseDown, set after the GLFW backend's NewFrame).
#include <imgui.h>

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "core/workspace/InputScript.h"

struct GLFWwindow;

namespace cardio {

class ScriptPlayer {
 public:
  using Clock = std::chrono::steady_clock;
  struct Callbacks {
    void (*mouseButton)(GLFWwindow*, int button, int action, int mods);
    void (*cursor)(GLFWwindow*, double x, double y);
    void (*scroll)(GLFWwindow*, double dx, double dy);
    void (*key)(GLFWwindow*, int key, int scancode, int action, int mods);
    std::function<void(const std::string&)> screenshot;  // after this frame is drawn
  };

  ScriptPlayer(const InputScript& script, GLFWwindow* window, Callbacks callbacks);

  // Delivers the next step unless a wait is running; call once a frame, after polling events.
  void step(Clock::time_point now);
  // Every step delivered and the last wait over.
  bool done() const { return next_ >= steps_.size() && Clock::now() >= waitUntil_; }
  // The script's cursor and buttons to ImGui (between the backend's NewFrame and ImGui's).
  void feedImGui(ImGuiIO& io) const;

  // GLFW's key code of a script key name (InputScript::keyNames).
  static int glfwKey(const std::string& name);

 private:
  enum class Action { Move, Press, Release, Scroll, Key, Screenshot, Wait };
  struct Event {
    Action action;
    double x = 0, y = 0;  // Move; Scroll: dy in y
    int code = 0;         // button or key
    std::string file;     // Screenshot
  };
  using Step = std::vector<Event>;  // delivered in one frame
  static Event event(Action action, double x = 0, double y = 0, int code = 0,
                     std::string file = {});
  void expand(const InputCommand& command);
  void deliver(const Event& event);

  GLFWwindow* window_;
  Callbacks callbacks_;
  std::vector<Step> steps_;
  std::size_t next_ = 0;
  Clock::time_point waitUntil_{};
  double x_ = 0, y_ = 0;
  bool down_[3] = {false, false, false};
};

}  // namespace cardio
