#include "ScriptPlayer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <map>

namespace cardio {

namespace {

int glfwButton(InputCommand::Button button) {
  switch (button) {
    case InputCommand::Button::Right:
      return GLFW_MOUSE_BUTTON_RIGHT;
    case InputCommand::Button::Middle:
      return GLFW_MOUSE_BUTTON_MIDDLE;
    default:
      return GLFW_MOUSE_BUTTON_LEFT;
  }
}

}  // namespace

int ScriptPlayer::glfwKey(const std::string& name) {
  static const std::map<std::string, int> named{
      {"space", GLFW_KEY_SPACE},    {"enter", GLFW_KEY_ENTER},
      {"escape", GLFW_KEY_ESCAPE},  {"tab", GLFW_KEY_TAB},
      {"left", GLFW_KEY_LEFT},      {"right", GLFW_KEY_RIGHT},
      {"up", GLFW_KEY_UP},          {"down", GLFW_KEY_DOWN},
      {"pageup", GLFW_KEY_PAGE_UP}, {"pagedown", GLFW_KEY_PAGE_DOWN},
      {"home", GLFW_KEY_HOME},      {"end", GLFW_KEY_END}};
  const auto it = named.find(name);
  if (it != named.end()) return it->second;
  // GLFW's letter and digit codes are their upper-case ASCII.
  if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  return GLFW_KEY_UNKNOWN;
}

ScriptPlayer::ScriptPlayer(const InputScript& script, GLFWwindow* window, Callbacks callbacks)
    : window_(window), callbacks_(std::move(callbacks)) {
  for (const InputCommand& c : script.commands()) expand(c);
}

ScriptPlayer::Event ScriptPlayer::event(Action action, double x, double y, int code,
                                        std::string file) {
  return Event{action, x, y, code, std::move(file)};
}

void ScriptPlayer::expand(const InputCommand& c) {
  using Kind = InputCommand::Kind;
  const int button = glfwButton(c.button);
  switch (c.kind) {
    case Kind::Wait:
      steps_.push_back({event(Action::Wait, c.waitMs)});
      break;
    case Kind::Move:
      steps_.push_back({event(Action::Move, c.x, c.y)});
      break;
    case Kind::Click:
      steps_.push_back({event(Action::Move, c.x, c.y)});
      steps_.push_back({event(Action::Press, 0, 0, button)});
      steps_.push_back({event(Action::Release, 0, 0, button)});
      break;
    case Kind::DoubleClick:
      steps_.push_back({event(Action::Move, c.x, c.y)});
      steps_.push_back({event(Action::Press, 0, 0, GLFW_MOUSE_BUTTON_LEFT),
                        event(Action::Release, 0, 0, GLFW_MOUSE_BUTTON_LEFT),
                        event(Action::Press, 0, 0, GLFW_MOUSE_BUTTON_LEFT),
                        event(Action::Release, 0, 0, GLFW_MOUSE_BUTTON_LEFT)});
      break;
    case Kind::Drag:
      steps_.push_back({event(Action::Move, c.x, c.y)});
      steps_.push_back({event(Action::Press, 0, 0, button)});
      for (int s = 1; s <= c.steps; ++s) {
        const double f = double(s) / c.steps;
        steps_.push_back({event(Action::Move, c.x + f * (c.x1 - c.x), c.y + f * (c.y1 - c.y))});
      }
      steps_.push_back({event(Action::Release, 0, 0, button)});
      break;
    case Kind::Scroll:
      steps_.push_back({event(Action::Move, c.x, c.y)});
      steps_.push_back({event(Action::Scroll, 0, c.dy)});
      break;
    case Kind::Key:
      steps_.push_back({event(Action::Key, 0, 0, glfwKey(c.text))});
      break;
    case Kind::Screenshot:
      steps_.push_back({event(Action::Screenshot, 0, 0, 0, c.text)});
      break;
  }
}

void ScriptPlayer::step(Clock::time_point now) {
  if (done() || now < waitUntil_) return;
  for (const Event& e : steps_[next_]) {
    if (e.action == Action::Wait)
      waitUntil_ = now + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double, std::milli>(e.x));
    else
      deliver(e);
  }
  ++next_;
}

void ScriptPlayer::deliver(const Event& e) {
  switch (e.action) {
    case Action::Move:
      x_ = e.x;
      y_ = e.y;
      callbacks_.cursor(window_, x_, y_);
      break;
    case Action::Press:
    case Action::Release: {
      const bool press = e.action == Action::Press;
      if (e.code >= 0 && e.code < 3) down_[e.code] = press;
      callbacks_.mouseButton(window_, e.code, press ? GLFW_PRESS : GLFW_RELEASE, 0);
      break;
    }
    case Action::Scroll:
      callbacks_.scroll(window_, 0, e.y);
      break;
    case Action::Key:
      callbacks_.key(window_, e.code, 0, GLFW_PRESS, 0);
      callbacks_.key(window_, e.code, 0, GLFW_RELEASE, 0);
      break;
    case Action::Screenshot:
      callbacks_.screenshot(e.file);
      break;
    case Action::Wait:
      break;
  }
}

void ScriptPlayer::feedImGui(ImGuiIO& io) const {
  io.MousePos = ImVec2(static_cast<float>(x_), static_cast<float>(y_));
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = down_[b];
}

}  // namespace cardio
