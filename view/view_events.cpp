#include "view/view_events.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "renderer/error.h"
#include "renderer/input_file.h"

namespace tcvol {

int keyCode(const std::string& nameIn) {
  std::string n = nameIn;
  for (auto& ch : n) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  // GLFW 3 key codes (glfw3.h); ui/ static_asserts a few against the header.
  if (n.size() == 1 && n[0] >= 'a' && n[0] <= 'z') return 65 + (n[0] - 'a');
  if (n.size() == 1 && n[0] >= '0' && n[0] <= '9') return 48 + (n[0] - '0');
  if (n.size() >= 2 && n.size() <= 3 && n[0] == 'f' && std::all_of(n.begin() + 1, n.end(), ::isdigit)) {
    int k = std::stoi(n.substr(1));
    if (k >= 1 && k <= 12) return 289 + k;
  }
  static const std::pair<const char*, int> named[] = {
      {"space", 32},  {"minus", 45},     {"equal", 61},  {"escape", 256},   {"enter", 257},
      {"tab", 258},   {"backspace", 259}, {"delete", 261}, {"right", 262},  {"left", 263},
      {"down", 264},  {"up", 265},       {"pageup", 266}, {"pagedown", 267}, {"home", 268},
      {"end", 269}};
  for (auto& [s, k] : named)
    if (n == s) return k;
  return -1;
}

namespace {

constexpr double kMaxValue = 1e6;  // positions, fractions, sizes
constexpr double kMaxWheel = 100;  // wheel notches in one event

struct LineReader {
  std::istringstream in;
  std::string source;
  int line;

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(source + ":" + std::to_string(line) + ": " + what);
  }
  bool peekWord(std::string& w) {
    auto pos = in.tellg();
    bool ok = static_cast<bool>(in >> w);
    in.clear();
    in.seekg(pos);
    return ok;
  }
  std::string word(const char* what) {
    std::string w;
    if (!(in >> w)) fail(std::string("expected ") + what);
    return w;
  }
  double number(const char* what, double limit = kMaxValue) { return toNumber(word(what), what, limit); }
  // A finite number within +-kMaxValue (NaN, Inf and absurd values stop at the boundary).
  double toNumber(const std::string& w, const char* what, double limit = kMaxValue) const {
    double v = 0;
    try {
      std::size_t used = 0;
      v = std::stod(w, &used);
      if (used != w.size()) throw std::invalid_argument(w);
    } catch (const std::exception&) {
      fail(std::string("expected ") + what + ", got '" + escapeForMessage(w) + "'");
    }
    if (!std::isfinite(v) || std::abs(v) > limit)
      fail(std::string(what) + " must be a finite number within +-" + shortNumber(limit) + ", got '" + escapeForMessage(w) + "'");
    return v;
  }
  // Strips "shift+", "ctrl+", "alt+" prefixes off `name`; their bits (ViewEvent::mods).
  int modifiers(std::string& name) {
    int mods = 0;
    for (std::size_t plus; (plus = name.find('+')) != std::string::npos && plus + 1 < name.size();) {
      std::string mod = name.substr(0, plus);
      for (auto& ch : mod) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      if (mod == "shift") mods |= 1;
      else if (mod == "ctrl") mods |= 2;
      else if (mod == "alt") mods |= 4;
      else fail("unknown modifier '" + escapeForMessage(mod) + "' (shift, ctrl, alt)");
      name = name.substr(plus + 1);
    }
    return mods;
  }
  int button() {
    std::string w;
    if (!peekWord(w)) return 0;
    if (w == "left" || w == "right" || w == "middle") {
      in >> w;
      return w == "left" ? 0 : w == "right" ? 1 : 2;
    }
    return 0;
  }
  ViewPos pos() {
    ViewPos p;
    std::string w = word("a position (X Y or @WIDGET FX FY)");
    if (w[0] == '@') {
      if (w.size() == 1) fail("empty widget name after '@'");
      p.widget = w.substr(1);
      p.x = number("the widget fraction FX");
      p.y = number("the widget fraction FY");
    } else {
      p.x = toNumber(w, "X (pixels)");
      p.y = number("Y (pixels)");
    }
    return p;
  }
  void end() {
    std::string extra;
    if (in >> extra) fail("unexpected '" + escapeForMessage(extra) + "'");
  }
};

}  // namespace

ViewScript ViewScript::parse(std::istream& input, const std::string& source) {
  ViewScript script;
  std::string text;
  for (int lineNo = 1; getLineLimited(input, text, source, lineNo); ++lineNo) {
    // '#' starts a comment unless inside a quoted string.
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '"') quoted = !quoted;
      else if (text[i] == '#' && !quoted) {
        text.erase(i);
        break;
      }
    }
    LineReader r{std::istringstream(text), source, lineNo};
    std::string first;
    if (!r.peekWord(first)) continue;
    const double f = r.number("a frame number", 1e300);  // bounded just below
    if (!(f >= 0 && f <= kMaxFrame) || f != std::floor(f))
      r.fail("the frame must be an integer in [0, " + std::to_string(kMaxFrame) + "], got " + shortNumber(f));
    const int frame = static_cast<int>(f);
    const std::string action = r.word("an action");
    auto add = [&](int at, ViewEvent::Kind kind) -> ViewEvent& {
      ViewEvent e;
      e.frame = at;
      e.kind = kind;
      e.line = lineNo;
      script.events.push_back(e);
      return script.events.back();
    };
    if (action == "move") {
      add(frame, ViewEvent::Kind::Move).pos = r.pos();
    } else if (action == "down" || action == "up") {
      add(frame, action == "down" ? ViewEvent::Kind::Down : ViewEvent::Kind::Up).button = r.button();
    } else if (action == "click") {
      const int b = r.button();
      add(frame, ViewEvent::Kind::Move).pos = r.pos();
      add(frame + 1, ViewEvent::Kind::Down).button = b;
      add(frame + 2, ViewEvent::Kind::Up).button = b;
    } else if (action == "dclick") {
      add(frame, ViewEvent::Kind::Move).pos = r.pos();
      for (int i = 0; i < 2; ++i) {
        add(frame + 1 + 2 * i, ViewEvent::Kind::Down);
        add(frame + 2 + 2 * i, ViewEvent::Kind::Up);
      }
    } else if (action == "drag") {
      // [MOD+...]BUTTON: the modifiers are held from the press to the release.
      int mods = 0;
      std::string w;
      if (r.peekWord(w) && w.find('+') != std::string::npos) {
        r.in >> w;
        mods = r.modifiers(w);
        if (w != "left" && w != "right" && w != "middle") r.fail("a drag's MOD+BUTTON needs a button (left, right, middle)");
      }
      const int b = mods ? (w == "left" ? 0 : w == "right" ? 1 : 2) : r.button();
      const ViewPos from = r.pos();
      ViewPos to = from;
      to.x = r.number(from.widget.empty() ? "the end X (pixels)" : "the end FX");
      to.y = r.number(from.widget.empty() ? "the end Y (pixels)" : "the end FY");
      int steps = 10;
      if (r.peekWord(w)) {
        const double s = r.number("STEPS");
        if (s < 1 || s > 10000 || s != static_cast<int>(s)) r.fail("STEPS must be an integer in [1, 10000]");
        steps = static_cast<int>(s);
      }
      add(frame, ViewEvent::Kind::Move).pos = from;
      ViewEvent& down = add(frame + 1, ViewEvent::Kind::Down);
      down.button = b;
      down.mods = mods;
      for (int i = 1; i <= steps; ++i) {
        ViewPos p = from;
        p.x = from.x + (to.x - from.x) * i / steps;
        p.y = from.y + (to.y - from.y) * i / steps;
        add(frame + 1 + i, ViewEvent::Kind::Move).pos = p;
      }
      ViewEvent& up = add(frame + 2 + steps, ViewEvent::Kind::Up);
      up.button = b;
      up.mods = mods;
    } else if (action == "wheel") {
      ViewEvent& e = add(frame, ViewEvent::Kind::Wheel);
      e.wheelY = r.number("DY");
      std::string w;
      if (r.peekWord(w)) e.wheelX = r.number("DX");
      if (std::abs(e.wheelY) > kMaxWheel || std::abs(e.wheelX) > kMaxWheel)
        r.fail("wheel DY DX must lie within +-" + shortNumber(kMaxWheel));
    } else if (action == "key") {
      std::string name = r.word("a key name");
      const int mods = r.modifiers(name);
      const int k = keyCode(name);
      if (k < 0) r.fail("unknown key '" + escapeForMessage(name) + "'");
      ViewEvent& down = add(frame, ViewEvent::Kind::KeyDown);
      down.key = k;
      down.mods = mods;
      ViewEvent& up = add(frame + 1, ViewEvent::Kind::KeyUp);
      up.key = k;
      up.mods = mods;
    } else if (action == "drop") {
      std::string s;
      if (!(r.in >> std::quoted(s)) || s.empty()) r.fail("expected a file name");
      add(frame, ViewEvent::Kind::Drop).text = s;
    } else if (action == "type" || action == "screenshot") {
      std::string s;
      if (!(r.in >> std::quoted(s)) || s.empty())
        r.fail(action == "type" ? "expected \"TEXT\"" : "expected a file name");
      add(frame, action == "type" ? ViewEvent::Kind::Text : ViewEvent::Kind::Screenshot).text = s;
    } else if (action == "image") {
      std::string s;
      if (!(r.in >> std::quoted(s)) || s.empty()) r.fail("expected a file name");
      ViewEvent& e = add(frame, ViewEvent::Kind::Image);
      e.text = s;
      std::string w;
      if (r.peekWord(w)) {
        e.scale = r.number("SCALE");
        if (!(e.scale >= 0.05 && e.scale <= 16)) r.fail("image SCALE must lie in [0.05, 16]");
      }
    } else if (action == "movie") {
      std::string path, out;
      if (!(r.in >> std::quoted(path)) || path.empty()) r.fail("expected a camera path file");
      if (!(r.in >> std::quoted(out)) || out.empty()) r.fail("expected the output (a new folder or FILE.mp4)");
      ViewEvent& e = add(frame, ViewEvent::Kind::Movie);
      e.cameraPath = path;
      e.text = out;
      std::string w;
      if (r.peekWord(w)) {
        e.scale = r.number("SCALE");
        if (!(e.scale >= 0.05 && e.scale <= 16)) r.fail("movie SCALE must lie in [0.05, 16]");
      }
    } else if (action == "resize") {
      const double w = r.number("W"), h = r.number("H");
      if (w < 64 || h < 64 || w > 16384 || h > 16384 || w != static_cast<int>(w) || h != static_cast<int>(h))
        r.fail("resize W H needs integers in [64, 16384]");
      ViewEvent& e = add(frame, ViewEvent::Kind::Resize);
      e.width = static_cast<int>(w);
      e.height = static_cast<int>(h);
    } else if (action == "quit") {
      add(frame, ViewEvent::Kind::Quit);
    } else if (action == "wait") {
      const std::string state = r.word("a state (levels, idle, steady N)");
      ViewEvent& e = add(frame, ViewEvent::Kind::Wait);
      e.text = state;
      if (state == "steady") {
        const double n = r.number("N");
        if (!(n >= 1 && n <= kMaxSteadyFrames) || n != std::floor(n))
          r.fail("wait steady N needs an integer in [1, " + std::to_string(kMaxSteadyFrames) + "]");
        e.count = static_cast<int>(n);
      } else if (state != "levels" && state != "idle") {
        r.fail("unknown state '" + escapeForMessage(state) + "' (levels, idle, steady N)");
      }
    } else {
      r.fail("unknown action '" + escapeForMessage(action) + "' (move down up click dclick drag wheel key type screenshot image movie drop quit resize wait)");
    }
    r.end();
  }
  std::stable_sort(script.events.begin(), script.events.end(),
                   [](const ViewEvent& a, const ViewEvent& b) { return a.frame < b.frame; });
  return script;
}

ViewScript ViewScript::load(const std::string& path) {
  requireRegularFile(path, "events file");
  std::ifstream in(path);
  if (!in) throw Error("cannot open events file '" + path + "'");
  return parse(in, path);
}

}  // namespace tcvol
