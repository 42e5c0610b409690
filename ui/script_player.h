#pragma once
// Plays an events file (view/view_events.h) into ImGui's input state, frame by frame, in
// the headless and the window path alike (after the platform backend's NewFrame, so a
// script wins over the real mouse).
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
    bool quit = false;
    int width = 0, height = 0;  // a resize asked for (0: none)
  };
  // Applies the events of `frame`; widget positions use `rects` from the frame before.
  // Throws Error for a widget that was not drawn.
  Actions apply(ImGuiIO& io, int frame, const WidgetRects& rects);
  bool empty() const { return script_.events.empty(); }
  int lastFrame() const { return script_.lastFrame(); }

 private:
  ViewScript script_;
  std::size_t next_ = 0;
  float mouseX_ = -1e6f, mouseY_ = -1e6f;  // ImGui's "no mouse" until the first move
  bool buttons_[3] = {false, false, false};
  int mods_ = 0;
};

}  // namespace tcvol::ui
