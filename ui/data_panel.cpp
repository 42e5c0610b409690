#include "ui/data_panel.h"

#include <imgui.h>

#include "io/format_registry.h"
#include "ui/widget_rects.h"

namespace tcvol::ui {

bool DrawDataPanel(DataPanelState& st, const SceneInfo& scene, bool opening, std::string& open) {
  bool request = false;
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 50);
  if (ImGui::InputTextWithHint("##path", "file, folder, FOLDER#N or builtin:NAME", st.path, sizeof st.path,
                               ImGuiInputTextFlags_EnterReturnsTrue))
    request = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", formatListText().c_str());  // io/format_registry.h
  noteItem("data.path");
  ImGui::SameLine();
  if (ImGui::Button("open")) request = true;
  noteItem("data.open");
  if (request) open = st.path;
  for (const char* name : {"efield", "marschner-lobb", "spheres"}) {
    if (name[0] != 'e') ImGui::SameLine();
    const std::string label = name;
    if (ImGui::SmallButton(label.c_str())) {
      open = "builtin:" + label;
      request = true;
    }
    noteItem(("data.builtin." + label).c_str());
  }
  ImGui::Separator();
  ImGui::TextWrapped("%s", scene.spec.c_str());
  noteItem("data.current");
  ImGui::Text("%dx%dx%d voxels, TF %s", scene.nx, scene.ny, scene.nz, scene.defaultTfName.c_str());
  ImGui::Text("%d levels of detail", scene.levels);
  if (!scene.openStage.empty()) {  // loading, building the levels, calibrating: on the render thread
    ImGui::ProgressBar(static_cast<float>(scene.openProgress), ImVec2(-1, 0), scene.openStage.c_str());
    noteItem("data.progress");
  } else if (opening) {
    ImGui::TextDisabled("opening...");
  }
  if (!scene.error.empty()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", scene.error.c_str());
    ImGui::PopTextWrapPos();
    noteItem("data.error");
  }
  return request && !open.empty();
}

}  // namespace tcvol::ui
