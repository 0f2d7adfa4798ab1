// The view --script format: every command parsed with its defaults, comments and blank lines
// skipped, and each kind of bad line refused with FILE:LINE and the reason.
#include <gtest/gtest.h>

#include <string>

#include "core/workspace/InputScript.h"

namespace cardio {
namespace {

using Kind = InputCommand::Kind;
using Button = InputCommand::Button;

TEST(InputScript, ParsesEveryCommand) {
  const InputScript s = InputScript::parse(
      "# a demo\n"
      "wait 250\n"
      "\n"
      "move 10 20   # trailing comment\n"
      "click 30.5 40 right\n"
      "double-click 1 2\n"
      "drag 0 0 100 50\n"
      "drag 5 6 7 8 middle 3\n"
      "drag 5 6 7 8 4\n"
      "scroll 9 10 -2\n"
      "key pageup\n"
      "key r\n"
      "screenshot out/a.png\n",
      "demo.txt");
  const auto& c = s.commands();
  ASSERT_EQ(c.size(), 11u);
  EXPECT_EQ(c[0].kind, Kind::Wait);
  EXPECT_EQ(c[0].waitMs, 250);
  EXPECT_EQ(c[0].line, 2);
  EXPECT_EQ(c[1].kind, Kind::Move);
  EXPECT_EQ(c[1].x, 10);
  EXPECT_EQ(c[1].y, 20);
  EXPECT_EQ(c[1].line, 4);
  EXPECT_EQ(c[2].kind, Kind::Click);
  EXPECT_EQ(c[2].x, 30.5);
  EXPECT_EQ(c[2].button, Button::Right);
  EXPECT_EQ(c[3].kind, Kind::DoubleClick);
  EXPECT_EQ(c[4].kind, Kind::Drag);
  EXPECT_EQ(c[4].x1, 100);
  EXPECT_EQ(c[4].y1, 50);
  EXPECT_EQ(c[4].button, Button::Left);
  EXPECT_EQ(c[4].steps, 10);
  EXPECT_EQ(c[5].button, Button::Middle);
  EXPECT_EQ(c[5].steps, 3);
  EXPECT_EQ(c[6].button, Button::Left);
  EXPECT_EQ(c[6].steps, 4);
  EXPECT_EQ(c[7].kind, Kind::Scroll);
  EXPECT_EQ(c[7].dy, -2);
  EXPECT_EQ(c[8].kind, Kind::Key);
  EXPECT_EQ(c[8].text, "pageup");
  EXPECT_EQ(c[9].text, "r");
  EXPECT_EQ(c[10].kind, Kind::Screenshot);
  EXPECT_EQ(c[10].text, "out/a.png");
}

std::string errorOf(const std::string& text) {
  try {
    InputScript::parse(text, "s.txt");
  } catch (const InputScriptError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(InputScript, RefusesBadLinesWithFileLineAndReason) {
  EXPECT_EQ(errorOf("wait 10\n\njump 1 2\n"),
            "s.txt:3: unknown command 'jump' (known: wait, move, click, double-click, drag, "
            "scroll, key, screenshot)");
  EXPECT_EQ(errorOf("click 10\n"), "s.txt:1: 'click' expects X Y [left|right|middle]");
  EXPECT_EQ(errorOf("move 1 2\nmove x 2\n"), "s.txt:2: X must be a number, got 'x'");
  EXPECT_EQ(errorOf("move -1 2\n"), "s.txt:1: X must not be negative, got '-1'");
  EXPECT_EQ(errorOf("click 1 2 side\n"),
            "s.txt:1: unknown button 'side' (known: left, right, middle)");
  EXPECT_EQ(errorOf("drag 1 2 3 4 left 0\n"),
            "s.txt:1: STEPS must be a whole number from 1 to 1000, got '0'");
  EXPECT_EQ(errorOf("drag 1 2 3 4 left 5 6\n"),
            "s.txt:1: 'drag' expects X0 Y0 X1 Y1 [left|right|middle] [STEPS]");
  EXPECT_NE(errorOf("key F13\n").find("s.txt:1: unknown key 'F13'"), std::string::npos);
  EXPECT_EQ(errorOf("screenshot a.jpg\n"), "s.txt:1: screenshot expects a .png file, got 'a.jpg'");
  EXPECT_EQ(errorOf("wait 10ms\n"), "s.txt:1: MS must be a number, got '10ms'");
  EXPECT_EQ(errorOf("scroll 1 2 nan\n"), "s.txt:1: DY must be a number, got 'nan'");
}

TEST(InputScript, LoadNamesAFileItCannotRead) {
  try {
    InputScript::load("/nonexistent/script.txt");
    FAIL() << "accepted a missing file";
  } catch (const InputScriptError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/script.txt: cannot read the script");
  }
}

}  // namespace
}  // namespace cardio
