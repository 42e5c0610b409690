#include "ui/tf_editor.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "ui/widget_rects.h"

namespace tcvol::ui {

namespace {

ImU32 colourOf(double r, double g, double b, double a = 1) {
  return IM_COL32(static_cast<int>(std::lround(255 * r)), static_cast<int>(std::lround(255 * g)),
                  static_cast<int>(std::lround(255 * b)), static_cast<int>(std::lround(255 * a)));
}

// The canvas: histogram, opacity curve, points. Edits `pts`; returns true if they changed.
bool drawCanvas(TfEditorState& st, std::vector<TfPoint>& pts, const TransferFunction& tf, const std::vector<double>& hist) {
  const float w = ImGui::GetContentRegionAvail().x, h = 110;
  ImGui::InvisibleButton("##tfcanvas", ImVec2(w, h), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  noteItem("tf.canvas");
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  auto toScreen = [&](double v, double op) {
    return ImVec2(a.x + static_cast<float>(v) * (b.x - a.x), b.y - static_cast<float>(op) * (b.y - a.y));
  };
  ImGuiIO& io = ImGui::GetIO();
  const double mv = std::clamp((io.MousePos.x - a.x) / (b.x - a.x), 0.f, 1.f);
  const double ma = std::clamp((b.y - io.MousePos.y) / (b.y - a.y), 0.f, 1.f);
  int hovered = -1;
  float best = 8.f * 8.f;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    const ImVec2 p = toScreen(pts[i].v, pts[i].a);
    const float d2 = (p.x - io.MousePos.x) * (p.x - io.MousePos.x) + (p.y - io.MousePos.y) * (p.y - io.MousePos.y);
    if (d2 < best) {
      best = d2;
      hovered = i;
    }
  }
  bool changed = false;
  if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
    if (hovered >= 0) {
      st.selected = st.dragging = hovered;
    } else {
      const auto c = tf.eval(mv);
      auto at = std::upper_bound(pts.begin(), pts.end(), mv, [](double v, const TfPoint& p) { return v < p.v; });
      const int i = static_cast<int>(at - pts.begin());
      pts.insert(at, TfPoint{mv, c[0], c[1], c[2], ma});
      st.selected = st.dragging = i;
      changed = true;
    }
  } else if (ImGui::IsItemClicked(ImGuiMouseButton_Right) && hovered >= 0 && pts.size() > 2) {
    pts.erase(pts.begin() + hovered);
    st.selected = st.dragging = -1;
    changed = true;
  } else if (st.dragging >= 0 && st.dragging < static_cast<int>(pts.size()) && ImGui::IsItemActive() &&
             io.MouseDown[ImGuiMouseButton_Left]) {
    TfPoint& p = pts[st.dragging];
    const double lo = st.dragging > 0 ? pts[st.dragging - 1].v : 0.0;
    const double hi = st.dragging + 1 < static_cast<int>(pts.size()) ? pts[st.dragging + 1].v : 1.0;
    const double v = std::clamp(mv, lo, hi);
    if (v != p.v || ma != p.a) {
      p.v = v;
      p.a = ma;
      changed = true;
    }
  }
  if (!io.MouseDown[ImGuiMouseButton_Left]) st.dragging = -1;

  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(a, b, IM_COL32(25, 27, 32, 255));
  if (!hist.empty()) {
    double top = 0;
    for (double c : hist) top = std::max(top, st.logScale ? std::log1p(c) : c);
    const float bw = (b.x - a.x) / hist.size();
    for (std::size_t i = 0; i < hist.size(); ++i) {
      const double c = st.logScale ? std::log1p(hist[i]) : hist[i];
      const float y = b.y - static_cast<float>(top > 0 ? c / top : 0) * (b.y - a.y);
      dl->AddRectFilled(ImVec2(a.x + i * bw, y), ImVec2(a.x + (i + 1) * bw, b.y), IM_COL32(75, 75, 85, 255));
    }
  }
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    dl->AddLine(toScreen(pts[i].v, pts[i].a), toScreen(pts[i + 1].v, pts[i + 1].a), IM_COL32(235, 235, 235, 255), 1.5f);
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    const ImVec2 p = toScreen(pts[i].v, pts[i].a);
    dl->AddCircleFilled(p, 4.5f, colourOf(pts[i].r, pts[i].g, pts[i].b));
    dl->AddCircle(p, 4.5f, i == st.selected ? IM_COL32(255, 255, 255, 255) : IM_COL32(120, 120, 120, 255), 12,
                  i == st.selected ? 2.f : 1.f);
  }
  dl->AddRect(a, b, IM_COL32(110, 110, 120, 255));
  // The colour strip: the TF's colour, darkened by its opacity.
  const float sy = b.y + 2, sh = 10;
  const int n = std::max(1, static_cast<int>(b.x - a.x));
  const TransferFunction shown(pts);
  for (int x = 0; x < n; ++x) {
    const auto c = shown.eval((x + 0.5) / n);
    const double k = 0.25 + 0.75 * c[3];
    dl->AddRectFilled(ImVec2(a.x + x, sy), ImVec2(a.x + x + 1, sy + sh), colourOf(c[0] * k, c[1] * k, c[2] * k));
  }
  ImGui::Dummy(ImVec2(w, sh + 4));
  return changed;
}

}  // namespace

bool DrawTfEditor(TfEditorState& st, TransferFunction& tf, const std::vector<double>& histogram) {
  std::vector<TfPoint> pts = tf.points();
  if (st.selected >= static_cast<int>(pts.size())) st.selected = -1;
  bool changed = drawCanvas(st, pts, tf, histogram);
  ImGui::Checkbox("log histogram", &st.logScale);
  noteItem("tf.log");
  ImGui::SameLine();
  ImGui::TextDisabled("%zu points", pts.size());

  if (st.selected >= 0) {
    TfPoint& p = pts[st.selected];
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.5f - 20);
    const double lo = st.selected > 0 ? pts[st.selected - 1].v : 0.0;
    const double hi = st.selected + 1 < static_cast<int>(pts.size()) ? pts[st.selected + 1].v : 1.0;
    const double zero = 0, one = 1;
    changed |= ImGui::DragScalar("v", ImGuiDataType_Double, &p.v, 0.002f, &lo, &hi, "%.3f", ImGuiSliderFlags_AlwaysClamp);
    noteItem("tf.point.v");
    ImGui::SameLine();
    changed |= ImGui::DragScalar("a", ImGuiDataType_Double, &p.a, 0.002f, &zero, &one, "%.3f", ImGuiSliderFlags_AlwaysClamp);
    noteItem("tf.point.a");
    ImGui::PopItemWidth();
    float rgb[3] = {static_cast<float>(p.r), static_cast<float>(p.g), static_cast<float>(p.b)};
    if (ImGui::ColorEdit3("colour", rgb, ImGuiColorEditFlags_NoInputs)) {
      p.r = std::clamp(static_cast<double>(rgb[0]), 0.0, 1.0);
      p.g = std::clamp(static_cast<double>(rgb[1]), 0.0, 1.0);
      p.b = std::clamp(static_cast<double>(rgb[2]), 0.0, 1.0);
      changed = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("delete point") && pts.size() > 2) {
      pts.erase(pts.begin() + st.selected);
      st.selected = -1;
      changed = true;
    }
    noteItem("tf.point.delete");
  } else {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("click: add a point, drag: move it, right-click: delete it");
    ImGui::PopTextWrapPos();
  }

  // Presets: take their colours (keeping our opacities) or the whole function.
  const auto names = TransferFunction::presetNames();
  if (!names.empty()) {
    st.preset = std::clamp(st.preset, 0, static_cast<int>(names.size()) - 1);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
    if (ImGui::BeginCombo("##preset", names[st.preset].c_str())) {
      for (int i = 0; i < static_cast<int>(names.size()); ++i)
        if (ImGui::Selectable(names[i].c_str(), i == st.preset)) st.preset = i;
      ImGui::EndCombo();
    }
    noteItem("tf.preset");
    ImGui::SameLine();
    const bool recolour = ImGui::Button("colours");
    noteItem("tf.recolour");
    ImGui::SameLine();
    const bool whole = ImGui::Button("load");
    noteItem("tf.loadpreset");
    if (recolour || whole) {
      try {
        const TransferFunction preset = TransferFunction::fromSpec(names[st.preset]);
        if (whole) {
          pts = preset.points();
          st.selected = -1;
        } else {
          for (auto& p : pts) {
            const auto c = preset.eval(p.v);
            p.r = c[0];
            p.g = c[1];
            p.b = c[2];
          }
        }
        changed = true;
      } catch (const std::exception& e) {
        st.message = e.what();
        st.messageIsError = true;
      }
    }
  }

  // Files.
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 90);
  ImGui::InputText("##tfpath", st.path, sizeof st.path);
  noteItem("tf.path");
  ImGui::SameLine();
  const bool save = ImGui::Button("save");
  noteItem("tf.save");
  ImGui::SameLine();
  const bool load = ImGui::Button("open");
  noteItem("tf.open");
  if (save) {
    try {
      TransferFunction(pts).save(st.path);
      st.message = std::string("saved ") + st.path;
      st.messageIsError = false;
    } catch (const std::exception& e) {
      st.message = e.what();
      st.messageIsError = true;
    }
  }
  if (load) {
    try {
      pts = TransferFunction::load(st.path).points();
      st.selected = -1;
      st.message = std::string("loaded ") + st.path;
      st.messageIsError = false;
      changed = true;
    } catch (const std::exception& e) {
      st.message = e.what();
      st.messageIsError = true;
    }
  }
  if (!st.message.empty()) {
    ImGui::PushTextWrapPos(0);
    if (st.messageIsError) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", st.message.c_str());
    else ImGui::TextDisabled("%s", st.message.c_str());
    ImGui::PopTextWrapPos();
    noteItem("tf.message");
  }
  if (changed) {
    try {
      tf = TransferFunction(pts);
    } catch (const std::exception& e) {  // cannot happen with the clamps above; keep the old TF
      st.message = e.what();
      st.messageIsError = true;
      return false;
    }
  }
  return changed;
}

void selectPreset(TfEditorState& st, const std::string& name) {
  const auto names = TransferFunction::presetNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) st.preset = static_cast<int>(i);
}

}  // namespace tcvol::ui
