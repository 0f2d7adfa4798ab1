#pragma once
// A recorded input script for `cardio4d view --script FILE` (docs/WORKSTATION.md): one command a
// line, '#' starts a comment, blank lines are skipped. Coordinates are window pixels, top-left
// origin; buttons are left (default), right or middle.
//   wait MS                         pause MS milliseconds (real time)
//   move X Y                        the cursor to (X, Y)
//   click X Y [BUTTON]              move there, press and release
//   double-click X Y                two left clicks in one frame
//   drag X0 Y0 X1 Y1 [BUTTON] [STEPS]  press at (X0, Y0), move in STEPS (default 10) equal steps
//                                   to (X1, Y1), release
//   scroll X Y DY                   move there and turn the wheel DY steps (positive: away)
//   key NAME                        press and release a key (a-z, 0-9, space, enter, escape, tab,
//                                   left, right, up, down, pageup, pagedown, home, end)
//   screenshot FILE.png             the window as drawn to FILE.png
#include <stdexcept>
#include <string>
#include <vector>

namespace cardio {

struct InputCommand {
  enum class Kind { Wait, Move, Click, DoubleClick, Drag, Scroll, Key, Screenshot };
  enum class Button { Left, Right, Middle };
  Kind kind = Kind::Wait;
  double x = 0, y = 0, x1 = 0, y1 = 0;  // Drag: from (x, y) to (x1, y1)
  Button button = Button::Left;
  int steps = 10;     // Drag
  double dy = 0;      // Scroll
  double waitMs = 0;  // Wait
  std::string text;   // Key: its name; Screenshot: the file
  int line = 0;       // where it came from
};

// A line that is not a command: what() is "FILE:LINE: reason".
struct InputScriptError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class InputScript {
 public:
  // `source` names the script in errors. Throws InputScriptError for the first bad line.
  static InputScript parse(const std::string& text, const std::string& source);
  // Throws InputScriptError naming the file when it cannot be read, or for a bad line.
  static InputScript load(const std::string& path);

  const std::vector<InputCommand>& commands() const { return commands_; }
  // The key names `key` accepts.
  static const std::vector<std::string>& keyNames();

 private:
  std::vector<InputCommand> commands_;
};

}  // namespace cardio
