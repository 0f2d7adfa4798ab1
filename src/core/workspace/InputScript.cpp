#include "core/workspace/InputScript.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace cardio {

namespace {

struct LineError {
  std::string reason;
};

double number(const std::string& word, const char* what) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(word, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != word.size() || !std::isfinite(v))
    throw LineError{std::string(what) + " must be a number, got '" + word + "'"};
  return v;
}

double coordinate(const std::string& word, const char* what) {
  const double v = number(word, what);
  if (v < 0) throw LineError{std::string(what) + " must not be negative, got '" + word + "'"};
  return v;
}

InputCommand::Button button(const std::string& word) {
  if (word == "left") return InputCommand::Button::Left;
  if (word == "right") return InputCommand::Button::Right;
  if (word == "middle") return InputCommand::Button::Middle;
  throw LineError{"unknown button '" + word + "' (known: left, right, middle)"};
}

void arity(const std::vector<std::string>& w, std::size_t least, std::size_t most,
           const char* usage) {
  if (w.size() < least + 1 || w.size() > most + 1)
    throw LineError{"'" + w[0] + "' expects " + usage};
}

InputCommand command(const std::vector<std::string>& w) {
  using Kind = InputCommand::Kind;
  InputCommand c;
  const std::string& verb = w[0];
  if (verb == "wait") {
    arity(w, 1, 1, "MS");
    c.kind = Kind::Wait;
    c.waitMs = coordinate(w[1], "MS");
  } else if (verb == "move" || verb == "click" || verb == "double-click") {
    const bool click = verb == "click";
    arity(w, 2, click ? 3 : 2, click ? "X Y [left|right|middle]" : "X Y");
    c.kind = verb == "move" ? Kind::Move : click ? Kind::Click : Kind::DoubleClick;
    c.x = coordinate(w[1], "X");
    c.y = coordinate(w[2], "Y");
    if (w.size() == 4) c.button = button(w[3]);
  } else if (verb == "drag") {
    arity(w, 4, 6, "X0 Y0 X1 Y1 [left|right|middle] [STEPS]");
    c.kind = Kind::Drag;
    c.x = coordinate(w[1], "X0");
    c.y = coordinate(w[2], "Y0");
    c.x1 = coordinate(w[3], "X1");
    c.y1 = coordinate(w[4], "Y1");
    std::size_t next = 5;
    if (w.size() > next && !std::isdigit(static_cast<unsigned char>(w[next][0])))
      c.button = button(w[next++]);
    if (w.size() > next) {
      const double steps = number(w[next++], "STEPS");
      if (steps < 1 || steps != std::floor(steps) || steps > 1000)
        throw LineError{"STEPS must be a whole number from 1 to 1000, got '" + w[next - 1] + "'"};
      c.steps = static_cast<int>(steps);
    }
    if (w.size() > next) throw LineError{"'drag' expects X0 Y0 X1 Y1 [left|right|middle] [STEPS]"};
  } else if (verb == "scroll") {
    arity(w, 3, 3, "X Y DY");
    c.kind = Kind::Scroll;
    c.x = coordinate(w[1], "X");
    c.y = coordinate(w[2], "Y");
    c.dy = number(w[3], "DY");
  } else if (verb == "key") {
    arity(w, 1, 1, "NAME");
    const auto& names = InputScript::keyNames();
    if (std::find(names.begin(), names.end(), w[1]) == names.end())
      throw LineError{"unknown key '" + w[1] +
                      "' (known: a-z, 0-9, space, enter, escape, tab, left, right, up, down, "
                      "pageup, pagedown, home, end)"};
    c.kind = Kind::Key;
    c.text = w[1];
  } else if (verb == "screenshot") {
    arity(w, 1, 1, "FILE.png");
    const std::string& f = w[1];
    if (f.size() < 5 || f.compare(f.size() - 4, 4, ".png") != 0)
      throw LineError{"screenshot expects a .png file, got '" + f + "'"};
    c.kind = Kind::Screenshot;
    c.text = f;
  } else {
    throw LineError{"unknown command '" + verb +
                    "' (known: wait, move, click, double-click, drag, scroll, key, screenshot)"};
  }
  return c;
}

}  // namespace

const std::vector<std::string>& InputScript::keyNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (char c = 'a'; c <= 'z'; ++c) n.emplace_back(1, c);
    for (char c = '0'; c <= '9'; ++c) n.emplace_back(1, c);
    for (const char* k : {"space", "enter", "escape", "tab", "left", "right", "up", "down",
                          "pageup", "pagedown", "home", "end"})
      n.emplace_back(k);
    return n;
  }();
  return names;
}

InputScript InputScript::parse(const std::string& text, const std::string& source) {
  InputScript script;
  std::istringstream in(text);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (w.empty()) continue;
    try {
      InputCommand c = command(w);
      c.line = number;
      script.commands_.push_back(c);
    } catch (const LineError& e) {
      throw InputScriptError(source + ":" + std::to_string(number) + ": " + e.reason);
    }
  }
  return script;
}

InputScript InputScript::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputScriptError(path + ": cannot read the script");
  std::stringstream s;
  s << in.rdbuf();
  return parse(s.str(), path);
}

}  // namespace cardio
