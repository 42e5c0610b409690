#include "ui/script_player.h"

#include <imgui.h>

#include "renderer/error.h"

namespace tcvol::ui {

ScriptPlayer::Actions ScriptPlayer::apply(ImGuiIO& io, int frame, const WidgetRects& rects, const StateCheck& holds) {
  Actions act;
  if (script_.events.empty()) return act;
  for (; next_ < script_.events.size() && script_.events[next_].frame <= frame - delay_; ++next_) {
    const ViewEvent& e = script_.events[next_];
    const std::string where = "events line " + std::to_string(e.line) + " (frame " + std::to_string(e.frame) + ")";
    if (e.kind == ViewEvent::Kind::Wait) {
      if (holds && holds(e)) {
        waiting_ = 0;
        continue;
      }
      if (++waiting_ > kMaxWaitFrames)
        throw Error(where + ": 'wait " + e.text + "' did not come true in " + std::to_string(kMaxWaitFrames) + " frames");
      ++delay_;
      break;
    }
    switch (e.kind) {
      case ViewEvent::Kind::Wait: break;  // above
      case ViewEvent::Kind::Move:
        if (e.pos.widget.empty()) {
          mouseX_ = static_cast<float>(e.pos.x);
          mouseY_ = static_cast<float>(e.pos.y);
        } else {
          auto it = rects.find(e.pos.widget);
          if (it == rects.end()) throw Error(where + ": widget '" + e.pos.widget + "' is not on screen (is its panel open? widgets exist from frame 2)");
          const WidgetRect& r = it->second;
          mouseX_ = static_cast<float>(r.x0 + e.pos.x * (r.x1 - r.x0));
          mouseY_ = static_cast<float>(r.y0 + e.pos.y * (r.y1 - r.y0));
        }
        break;
      case ViewEvent::Kind::Down:
        buttons_[e.button] = true;
        if (e.mods) mods_ = e.mods;  // a drag with modifiers held
        break;
      case ViewEvent::Kind::Up:
        buttons_[e.button] = false;
        if (e.mods) mods_ = 0;
        break;
      case ViewEvent::Kind::Wheel:
        io.MouseWheel += static_cast<float>(e.wheelY);
        io.MouseWheelH += static_cast<float>(e.wheelX);
        break;
      case ViewEvent::Kind::KeyDown:
        io.KeysDown[e.key] = true;
        mods_ = e.mods;
        break;
      case ViewEvent::Kind::KeyUp:
        io.KeysDown[e.key] = false;
        mods_ = 0;
        break;
      case ViewEvent::Kind::Text: io.AddInputCharactersUTF8(e.text.c_str()); break;
      case ViewEvent::Kind::Screenshot: act.screenshots.push_back(e.text); break;
      case ViewEvent::Kind::Image: act.images.emplace_back(e.text, e.scale); break;
      case ViewEvent::Kind::Drop: act.drops.push_back(e.text); break;
      case ViewEvent::Kind::Movie: act.movies.push_back(e); break;
      case ViewEvent::Kind::Quit: act.quit = true; break;
      case ViewEvent::Kind::Resize:
        act.width = e.width;
        act.height = e.height;
        break;
    }
  }
  // The scripted state holds across frames (the GLFW backend rewrites io every frame).
  io.MousePos = ImVec2(mouseX_, mouseY_);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = buttons_[b];
  io.KeyShift = mods_ & 1;
  io.KeyCtrl = mods_ & 2;
  io.KeyAlt = mods_ & 4;
  return act;
}

}  // namespace tcvol::ui
