#include "ui/data_panel.h"

#include <cstdio>
#include <filesystem>

#include <imgui.h>

#include "io/format_registry.h"
#include "ui/widget_rects.h"

namespace tcvol::ui {

bool DrawDataPanel(DataPanelState& st, const SceneInfo& scene, bool opening, const std::vector<std::string>& recent,
                   DataPanelActions& act) {
  bool request = false;
  std::string& open = act.open;
  ImGui::SetNextItemWidth(-1);  // the whole width: paths are long
  if (ImGui::InputTextWithHint("##path", "file, folder, FOLDER#N or builtin:NAME", st.path, sizeof st.path,
                               ImGuiInputTextFlags_EnterReturnsTrue))
    request = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", formatListText().c_str());  // io/format_registry.h
  noteItem("data.path");
  if (ImGui::Button("open")) request = true;
  noteItem("data.open");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("open the file, folder or builtin:NAME typed above (or Enter)");
  ImGui::SameLine();
  if (ImGui::Button("browse...")) openFileBrowser(st.browser, st.path);
  noteItem("data.browse");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("browse for a file or a folder");
  if (request) open = st.path;
  std::string picked;
  if (DrawFileBrowser(st.browser, picked)) {
    std::snprintf(st.path, sizeof st.path, "%s", picked.c_str());
    open = picked;
    request = true;
  }
  if (!scene.openStage.empty() || opening) {  // reading, preparing: on the render thread
    const float w = ImGui::GetContentRegionAvail().x - 70;
    if (scene.openProgress >= 0 && !scene.openStage.empty()) {
      ImGui::ProgressBar(static_cast<float>(scene.openProgress), ImVec2(w, 0), scene.openStage.c_str());
    } else {  // a phase that reports no fraction: said in words, no bar that pretends
      ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + w);
      ImGui::TextWrapped("%s ...", scene.openStage.empty() ? "opening" : scene.openStage.c_str());
      ImGui::PopTextWrapPos();
    }
    noteItem("data.progress");
    ImGui::SameLine();
    if (ImGui::Button("cancel##open")) act.cancel = true;
    noteItem("data.cancel");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("keep the volume shown; a file being read is read to its end, then dropped");
  } else if (!scene.prepared && scene.readyLevels < scene.levels) {
    char line[64];
    std::snprintf(line, sizeof line, "levels ready %d / %d", scene.readyLevels, scene.levels);
    ImGui::ProgressBar(static_cast<float>(scene.readyLevels) / scene.levels, ImVec2(-1, 0), line);
    noteItem("data.levels");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("the coarser levels of detail and their TF structures, built in the background;\n"
                        "the view works meanwhile with the levels ready");
  }
  if (!scene.error.empty()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", scene.error.c_str());
    ImGui::PopTextWrapPos();
    noteItem("data.error");
  }
  ImGui::TextDisabled("built-in");
  for (const char* name : {"efield", "marschner-lobb", "spheres"}) {
    if (name[0] != 'e') ImGui::SameLine();
    const std::string label = name;
    if (ImGui::SmallButton(label.c_str())) {
      open = "builtin:" + label;
      request = true;
    }
    noteItem(("data.builtin." + label).c_str());
  }
  if (!recent.empty()) {
    ImGui::TextDisabled("recent");
    for (std::size_t i = 0; i < recent.size(); ++i) {
      const std::string name = std::filesystem::path(recent[i]).filename().string();
      ImGui::PushID(static_cast<int>(i));
      if (ImGui::Selectable(name.empty() ? recent[i].c_str() : name.c_str(), recent[i] == scene.spec, 0,
                            ImVec2(ImGui::CalcTextSize(name.empty() ? recent[i].c_str() : name.c_str()).x, 0))) {
        open = recent[i];
        std::snprintf(st.path, sizeof st.path, "%s", recent[i].c_str());
        request = true;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", recent[i].c_str());
      noteItem(("data.recent." + std::to_string(i)).c_str());
      // The folder it is in, so two files of one name tell apart.
      const std::string folder = std::filesystem::path(recent[i]).parent_path().filename().string();
      if (!folder.empty()) {
        ImGui::SameLine();
        ImGui::TextDisabled("in %s", folder.c_str());
      }
      ImGui::PopID();
    }
  }
  ImGui::Separator();
  ImGui::TextWrapped("%s", scene.spec.c_str());
  noteItem("data.current");
  ImGui::Text("%dx%dx%d voxels, TF %s", scene.nx, scene.ny, scene.nz, scene.defaultTfName.c_str());
  ImGui::Text("%d levels of detail", scene.levels);
  return request && !open.empty();
}

}  // namespace tcvol::ui
