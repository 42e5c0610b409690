#pragma once
// Plays an events file (view/view_events.h) into ImGui's input state, frame by frame, in
// the headless and the window path alike (after the platform backend's NewFrame, so a
// script wins over the real mouse).
#include <functional>
#include <string>
#include <vector>

#include "view/view_events.h"
#include "ui/widget_rects.h"

struct ImGuiIO;

namespace tcvol::ui {

class ScriptPlayer {
 public:
  ScriptPlayer() = default;
  explicit ScriptPlayer(ViewScript script) : script_(std::move(script)) {}

  struct Actions {
    std::vector<std::string> screenshots;
    std::vector<std::pair<std::string, double>> images;  // the rendered image alone: file, scale
    std::vector<std::string> drops;                       // files dropped on the window
    std::vector<ViewEvent> movies;                        // movie PATH OUT SCALE
    bool quit = false;
    int width = 0, height = 0;  // a resize asked for (0: none)
  };
  // Whether the viewer is in the state a wait event names (view/view_events.h).
  using StateCheck = std::function<bool(const ViewEvent&)>;
  // Applies the events of `frame`; widget positions use `rects` from the frame before. A
  // wait whose state does not hold yet stops there: the script's later frames move on by
  // one. Throws Error for a widget that was not drawn and for a wait past kMaxWaitFrames.
  Actions apply(ImGuiIO& io, int frame, const WidgetRects& rects, const StateCheck& holds);
  bool empty() const { return script_.events.empty(); }
  // The script's last frame, moved on by the frames its waits took so far.
  int lastFrame() const { return script_.events.empty() ? -1 : script_.lastFrame() + delay_; }

 private:
  ViewScript script_;
  std::size_t next_ = 0;
  float mouseX_ = -1e6f, mouseY_ = -1e6f;  // ImGui's "no mouse" until the first move
  bool buttons_[3] = {false, false, false};
  int mods_ = 0;
  int delay_ = 0;   // frames the waits held the script
  int waiting_ = 0; // frames the current wait has held it
};

}  // namespace tcvol::ui
