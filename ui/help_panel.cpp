#include "ui/help_panel.h"

#include <imgui.h>

namespace tcvol::ui {

const Shortcut kShortcuts[] = {
    {"left drag", "rotate (arcball)"},
    {"right drag / wheel", "zoom"},
    {"middle drag", "pan"},
    {"double-click", "reset the view"},
    {"Ctrl + left drag", "move the active clip plane (Clip tab)"},
    {"R", "reset view and tracker"},
    {"arrows", "azimuth / elevation 5 deg"},
    {"+ / -", "zoom in / out"},
    {"S", "shading on / off"},
    {"1 2 3", "stereo off / anaglyph / side-by-side"},
    {"P", "the image alone (tcvol-view-N.png)"},
    {"Shift+P", "the window, panels included"},
    {"O", "axes, scale and colour bar on / off"},
    {"Ctrl+Z", "undo (Ctrl+Shift+Z: redo)"},
    {"drop a file", "open it"},
    {"C", "record camera path on / off"},
    {"V", "play the camera path"},
    {"F1", "this help"},
    {"F2", "hide / show the panels"},
    {"Q / Esc", "quit"},
};
const int kShortcutCount = static_cast<int>(sizeof kShortcuts / sizeof kShortcuts[0]);

void DrawHelpPanel() {
  if (ImGui::BeginTable("##keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    for (int i = 0; i < kShortcutCount; ++i) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(kShortcuts[i].keys);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(kShortcuts[i].what);
    }
    ImGui::EndTable();
  }
  ImGui::TextWrapped("Shortcuts act when no text field has the keyboard.");
}

}  // namespace tcvol::ui
