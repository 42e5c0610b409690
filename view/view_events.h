#pragma once
// Scripted input for the viewer (`tcvol view --events FILE`): mouse moves, drags, clicks,
// wheel, keys and text at given frames, so tests drive the panels as a user would.
// Format (docs/viewer.md, "Events file"): one action a line, '#' comments,
//   FRAME move POS                       FRAME down|up [BUTTON]
//   FRAME click [BUTTON] POS             FRAME dclick POS
//   FRAME drag [[MOD+]BUTTON] POS TX TY [STEPS]   FRAME wheel DY [DX]
//   FRAME key [MOD+]NAME                 FRAME type "TEXT"
//   FRAME screenshot FILE                FRAME quit
//   FRAME image FILE [SCALE]             (the rendered image alone, offscreen, SCALE x its size)
//   FRAME drop FILE                      (a file dropped on the window)
//   FRAME movie PATH OUT [SCALE]         (every frame of a camera path, offscreen: view/movie.h)
//   FRAME resize W H                     (the window, or the offscreen buffer)
//   FRAME wait levels|idle|steady N      (the script pauses until the viewer is in that state)
// POS is `X Y` in window pixels (top left is 0 0) or `@WIDGET FX FY`, fractions of a named
// widget's rectangle as drawn in the frame before (e.g. @tracker.pad 0.5 0.5); widgets are
// known from frame 2 on (ImGui lays some out in its first frame).
// A drag ends at TX TY in the coordinates of its start (pixels, or fractions of the same
// widget). BUTTON is left (default), right or middle; MOD+ (shift+, ctrl+, alt+) holds the
// modifier from the press to the release. Compound actions span several frames: click
// moves at FRAME, presses at FRAME+1, releases at FRAME+2.
// A wait holds the script (every later frame number moves on by the frames it waited) until
// the viewer reaches a state: `levels` the volume is opened and its levels built, `idle` the
// full-quality image is shown, `steady N` the last N frames shown were rendered at the
// current budget with one choice (level, step, image sampling), each planned once every
// level was ready and the calibration adopted. Tests wait for states, never for a count of frames.
#include <istream>
#include <string>
#include <vector>

namespace tcvol {

struct ViewPos {
  std::string widget;  // empty: x, y are window pixels
  double x = 0, y = 0;
};

struct ViewEvent {
  enum class Kind { Move, Down, Up, Wheel, KeyDown, KeyUp, Text, Screenshot, Image, Drop, Quit, Resize, Wait, Movie };
  int frame = 0;
  Kind kind = Kind::Move;
  ViewPos pos;                  // Move
  int button = 0;               // Down, Up: 0 left, 1 right, 2 middle (ImGui's order)
  double wheelX = 0, wheelY = 0;
  int width = 0, height = 0;    // Resize
  int key = 0;                  // KeyDown, KeyUp: a GLFW key code
  int mods = 0;                 // bit 0 shift, 1 ctrl, 2 alt (GLFW_MOD_*); KeyDown, KeyUp, a drag's Down and Up
  std::string text;             // Text: UTF-8 characters; Screenshot, Image, Drop: the file; Wait: the state
  std::string cameraPath;       // Movie: the camera path file (text: the output)
  double scale = 1;             // Image, Movie: times the render size
  int count = 0;                // Wait steady: the frames
  int line = 0;                 // in the events file, for messages
};

// The last frame an events file may name (a script of 10^6 frames runs for hours).
constexpr int kMaxFrame = 1000000;
// The most frames one wait may hold the script (then the run stops with an error) and the
// most frames `steady N` may ask for.
constexpr int kMaxWaitFrames = 100000;
constexpr int kMaxSteadyFrames = 1000;

struct ViewScript {
  std::vector<ViewEvent> events;  // sorted by frame, file order within a frame

  static ViewScript parse(std::istream& in, const std::string& source);  // throws Error
  static ViewScript load(const std::string& path);
  int lastFrame() const { return events.empty() ? -1 : events.back().frame; }
};

// GLFW key code of a key name ("a".."z", "0".."9", "f1".."f12", "enter", "escape", "tab",
// "backspace", "delete", "space", "left", "right", "up", "down", "home", "end", "minus",
// "equal", "pageup", "pagedown"); -1 if unknown. Case-insensitive.
int keyCode(const std::string& name);

}  // namespace tcvol
