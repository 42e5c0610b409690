#include "ui/file_browser.h"

#include <algorithm>
#include <filesystem>

#include <imgui.h>

#include "ui/widget_rects.h"

namespace tcvol::ui {

namespace fs = std::filesystem;

namespace {

void enter(FileBrowserState& st, const std::string& folder) {
  st.listing = listFolder(folder, st.allFiles, st.hidden);
  st.selected = st.listing.entries.empty() ? -1 : 0;
}

std::string entryPath(const FileBrowserState& st, int i) {
  return (fs::path(st.listing.folder) / st.listing.entries[static_cast<std::size_t>(i)].name).string();
}

}  // namespace

void openFileBrowser(FileBrowserState& st, const std::string& near) {
  std::error_code ec;
  std::string folder = ".";
  if (!near.empty() && near.rfind("builtin:", 0) != 0) {
    const fs::path p(near.substr(0, near.find('#')));  // FOLDER#N: the folder
    if (fs::is_directory(p, ec)) folder = p.string();
    else if (fs::is_directory(p.parent_path(), ec)) folder = p.parent_path().string();
  }
  enter(st, folder);
  st.open = st.justOpened = true;
}

bool DrawFileBrowser(FileBrowserState& st, std::string& picked) {
  if (!st.open) return false;
  if (st.justOpened) {
    ImGui::OpenPopup("Open a volume");
    st.justOpened = false;
  }
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + vp->Size.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(vp->Size.x * 0.8f, vp->Size.y * 0.8f), ImGuiCond_Always);
  if (!ImGui::BeginPopupModal("Open a volume", nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings)) {
    st.open = false;
    return false;
  }
  bool done = false;
  std::string go;  // a folder to enter after this frame's list
  if (ImGui::Button("up")) go = parentFolder(st.listing.folder);
  noteItem("browser.up");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the folder above (Backspace)");
  ImGui::SameLine();
  ImGui::TextWrapped("%s", st.listing.folder.c_str());
  noteItem("browser.folder");
  if (ImGui::Checkbox("all files", &st.allFiles)) go = st.listing.folder;
  noteItem("browser.allfiles");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("also files no reader claims by their ending (a probe of the first bytes may still read them)");
  ImGui::SameLine();
  if (ImGui::Checkbox("hidden", &st.hidden)) go = st.listing.folder;
  noteItem("browser.hidden");
  if (!st.listing.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", st.listing.error.c_str());

  const float footer = ImGui::GetFrameHeightWithSpacing() + ImGui::GetStyle().ItemSpacing.y;
  ImGui::BeginChild("##entries", ImVec2(0, -footer), true);
  noteItem("browser.list");
  const int n = static_cast<int>(st.listing.entries.size());
  int activate = -1;  // an entry double-clicked or Enter'ed
  for (int i = 0; i < n; ++i) {
    const FolderEntry& e = st.listing.entries[static_cast<std::size_t>(i)];
    const std::string label = e.folder ? e.name + "/" : e.name;
    ImGui::PushID(i);
    if (e.folder) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.55f, 0.75f, 1.f, 1.f));
    if (ImGui::Selectable(label.c_str(), st.selected == i, ImGuiSelectableFlags_AllowDoubleClick)) {
      st.selected = i;
      if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) activate = i;
    }
    if (e.folder) ImGui::PopStyleColor();
    noteItem(("browser.entry." + std::to_string(i)).c_str());
    if (st.selected == i && ImGui::IsWindowAppearing()) ImGui::SetScrollHereY();
    ImGui::PopID();
  }
  if (n == 0 && st.listing.error.empty()) ImGui::TextDisabled("%s", st.allFiles ? "(empty)" : "(no folders and no volume files here)");
  // The keyboard: up / down, Enter, Backspace, Escape.
  auto key = [](ImGuiKey k) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(k)); };
  if (n > 0 && key(ImGuiKey_DownArrow)) {
    st.selected = std::min(n - 1, st.selected + 1);
    ImGui::SetScrollHereY();
  }
  if (n > 0 && key(ImGuiKey_UpArrow)) st.selected = std::max(0, st.selected - 1);
  if (key(ImGuiKey_Enter) && st.selected >= 0 && st.selected < n) activate = st.selected;
  if (key(ImGuiKey_Backspace)) go = parentFolder(st.listing.folder);
  ImGui::EndChild();

  if (activate >= 0) {
    if (st.listing.entries[static_cast<std::size_t>(activate)].folder) go = entryPath(st, activate);
    else {
      picked = entryPath(st, activate);
      done = true;
    }
  }
  const bool canOpen = st.selected >= 0 && st.selected < n;
  if (ImGui::Button("open") && canOpen) {
    picked = entryPath(st, st.selected);  // a folder too: it may be a DICOM series
    done = true;
  }
  noteItem("browser.open");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("open the selection (a folder as a volume: a DICOM series); Enter or a double-click enters a folder");
  ImGui::SameLine();
  if (ImGui::Button("open folder")) {
    picked = st.listing.folder;
    done = true;
  }
  noteItem("browser.openfolder");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("open the folder shown as a volume (a DICOM series, a TIFF stack)");
  ImGui::SameLine();
  if (ImGui::Button("cancel") || key(ImGuiKey_Escape)) {
    st.open = false;
    ImGui::CloseCurrentPopup();
  }
  noteItem("browser.cancel");
  if (done) {
    st.open = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  if (!go.empty() && st.open) enter(st, go);
  return done;
}

}  // namespace tcvol::ui
