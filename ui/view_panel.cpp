#include "ui/view_panel.h"

#include <cstdio>

#include <imgui.h>

#include "ui/widget_rects.h"

namespace tcvol::ui {

bool DrawViewPanel(ViewPanelState& st, Settings& s, double& renderScale, const PathStatus& path, ViewPanelActions& act) {
  bool changed = false;
  CameraParams& c = s.camera;
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x - 90);
  const double aLo = -360, aHi = 360, eLo = -90, eHi = 90, zLo = 0.05, zHi = 50, pLo = -1e5, pHi = 1e5;
  changed |= ImGui::DragScalar("azimuth", ImGuiDataType_Double, &c.azimuth, 0.5f, &aLo, &aHi, "%.1f");
  noteItem("view.azimuth");
  changed |= ImGui::DragScalar("elevation", ImGuiDataType_Double, &c.elevation, 0.5f, &eLo, &eHi, "%.1f");
  changed |= ImGui::DragScalar("roll", ImGuiDataType_Double, &c.roll, 0.5f, &aLo, &aHi, "%.1f");
  changed |= ImGui::DragScalar("zoom", ImGuiDataType_Double, &c.zoom, 0.01f, &zLo, &zHi, "%.3f", ImGuiSliderFlags_Logarithmic);
  noteItem("view.zoom");
  changed |= ImGui::DragScalar("pan x", ImGuiDataType_Double, &c.panX, 1.f, &pLo, &pHi, "%.0f px");
  changed |= ImGui::DragScalar("pan y", ImGuiDataType_Double, &c.panY, 1.f, &pLo, &pHi, "%.0f px");
  const double sLo = 0.1, sHi = 1;
  changed |= ImGui::SliderScalar("render scale", ImGuiDataType_Double, &renderScale, &sLo, &sHi, "%.2f");
  noteItem("view.scale");
  int stereo = static_cast<int>(s.stereo);
  if (ImGui::Combo("stereo", &stereo, "off\0red-cyan anaglyph\0side by side\0")) {
    s.stereo = static_cast<StereoMode>(stereo);
    changed = true;
  }
  noteItem("view.stereo");
  const double eyeLo = 0, eyeHi = 20;
  changed |= ImGui::SliderScalar("eye angle", ImGuiDataType_Double, &s.eyeSeparation, &eyeLo, &eyeHi, "%.1f deg");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("stereo: the angle between the two eyes' views (degrees of azimuth)");
  ImGui::PopItemWidth();
  if (ImGui::Button("reset view")) act.reset = true;
  noteItem("view.reset");
  ImGui::SameLine();
  if (ImGui::Button("screenshot")) act.screenshot = true;
  noteItem("view.screenshot");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("P: the rendered image alone at full quality, at the size chosen here (tcvol-view-NNN.png);\n"
                      "Shift+P or 'with panels': the window as shown");
  int scale = st.imageScale >= 4 ? 2 : st.imageScale >= 2 ? 1 : 0;
  ImGui::SetNextItemWidth(60);
  if (ImGui::Combo("##imagescale", &scale, "1x\0" "2x\0" "4x\0")) st.imageScale = scale == 2 ? 4 : scale == 1 ? 2 : 1;
  noteItem("view.imagescale");
  ImGui::SameLine();
  ImGui::Checkbox("with panels", &st.withPanels);
  noteItem("view.withpanels");

  ImGui::Separator();
  ImGui::TextDisabled("camera path");
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
  ImGui::InputText("##pathfile", st.pathFile, sizeof st.pathFile);
  noteItem("view.pathfile");
  if (ImGui::Button(path.recording ? "stop recording" : "record")) act.toggleRecord = true;
  noteItem("view.record");
  ImGui::SameLine();
  if (ImGui::Button("save")) act.savePath = true;
  noteItem("view.savepath");
  ImGui::SameLine();
  if (ImGui::Button(path.playing ? "stop" : "play")) (path.playing ? act.stopPlay : act.playPath) = true;
  noteItem("view.play");
  ImGui::SameLine();
  ImGui::Checkbox("loop", &st.loop);
  // A movie of the path named above, rendered on the render thread frame by frame.
  if (path.movieRunning) {
    char line[64];
    std::snprintf(line, sizeof line, "movie: frame %d / %d", path.movieDone, path.movieTotal);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 70);
    ImGui::ProgressBar(path.movieTotal > 0 ? static_cast<float>(path.movieDone) / path.movieTotal : 0.f, ImVec2(ImGui::GetContentRegionAvail().x - 70, 0), line);
    noteItem("view.movieprogress");
    ImGui::SameLine();
    if (ImGui::Button("cancel##movie")) act.cancelMovie = true;
    noteItem("view.moviecancel");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("stop after the frame being rendered; nothing of the movie is kept");
  } else {
    if (ImGui::Button("movie")) act.movie = true;
    noteItem("view.movie");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("every frame of the path file above at full quality, at the screenshot size (1x 2x 4x),\n"
                        "to a new folder tcvol-movie-NNN of frame-NNNNN.png%s; the view stays usable, its image waits",
                        path.mp4 ? " (or tcvol-movie-NNN.mp4 with MP4)" : "");
    if (path.mp4) {
      ImGui::SameLine();
      ImGui::Checkbox("MP4", &st.movieMp4);
      noteItem("view.moviemp4");
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("an MP4 file (H.264) instead of a folder of PNG images");
    }
  }
  if (path.recording) ImGui::Text("recording: %zu frames", path.recorded);
  else if (path.playing) ImGui::Text("playing %zu / %zu", path.playFrame, path.playLength);
  else if (path.recorded) ImGui::Text("%zu frames recorded", path.recorded);
  return changed;
}

}  // namespace tcvol::ui
