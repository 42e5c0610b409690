#include "ui/viewer_app.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include "io/settings_json.h"
#include "io/video_writer.h"
#include "renderer/atomic_file.h"
#include "view/scene.h"
#include "view/session_state.h"
#include "view/view_events.h"
#include "ui/clip_panel.h"
#include "ui/help_panel.h"
#include "ui/overlays.h"

namespace tcvol::ui {

namespace {

// view/view_events.cpp spells GLFW's key codes out; keep them honest.
static_assert(GLFW_KEY_A == 65 && GLFW_KEY_0 == 48 && GLFW_KEY_F1 == 290 && GLFW_KEY_ENTER == 257 &&
              GLFW_KEY_ESCAPE == 256 && GLFW_KEY_BACKSPACE == 259 && GLFW_KEY_UP == 265 && GLFW_KEY_END == 269);

const char* const kTabs[] = {"tracker", "budget", "tf", "data", "view", "clip", "help"};
const char* const kTabLabels[] = {"Track", "Budget", "TF", "Data", "View", "Clip", "?"};  // short: all seven fit the panel
const char* const kTabTips[] = {"the 6-DOF tracker: move and turn the volume",
                                "the frame-time budget and the level of detail",
                                "the transfer function over the histogram",
                                "open a file or a built-in volume",
                                "camera, stereo, screenshots, camera paths and movies",
                                "projection (blend, MIP, MinIP), crop box and clip planes",
                                "help: every shortcut"};
constexpr int kTabCount = 7;

}  // namespace

ViewerApp::ViewerApp(const ViewOptions& opt) : opt_(opt), settings_(opt.settings), renderScale_(opt.renderScale) {
  Scene scene = loadScene(opt.scene);
  if (opt.tf) scene.tf = TransferFunction(*opt.tf);  // a restored session's TF
  tf_ = scene.tf;
  pose_ = sanitized(opt.pose);
  worker_ = std::make_unique<RenderWorker>(std::move(scene), opt.scene);
  scene_ = worker_->scene();
  sceneVersion_ = scene_.version;
  axes_ = patientAxes(scene_.placement);
  settings_.camera = frontCamera();
  selectPreset(tfEditor_, scene_.defaultTfName);
  // Budget 0 on the command line: time-critical rendering off, at --level; the slider keeps
  // the viewer's default budget for when it is switched on.
  budgetPanel_.timeCritical = opt.timeCritical.value_or(settings_.budgetMs > 0);
  if (settings_.budgetMs <= 0) settings_.budgetMs = kViewerBudgetMs;
  frameLog_ = nlohmann::json::array();
  for (int i = 0; i < kTabCount; ++i)
    if (opt.panel == kTabs[i]) selectTab_ = i;
  if (!opt.play.empty()) {
    playing_ = CameraPath::load(opt.play);
    isPlaying_ = true;
  }
  recording_ = !opt.record.empty();
  showOverlays_ = opt.overlays;
  recent_ = RecentFiles(RecentFiles::defaultFile());
  std::string warning = recent_.load();  // a broken list is ignored, never an error
  if (warning.empty()) {
    recent_.add(scene_.spec);
    warning = recent_.save();
  }
  if (!warning.empty()) {
    std::fprintf(stderr, "tcvol: %s\n", warning.c_str());
    message_ = warning;
  }
  cancelVersion_ = scene_.cancelVersion;
}

ViewerApp::~ViewerApp() {
  if (movie_) movie_->cancel = true;
}

std::string ViewerApp::takeScreenshotRequest() {
  std::string s;
  std::swap(s, screenshotRequest_);
  return s;
}

// The command line's camera taken relative to the volume's front view (view/orientation.h).
CameraParams ViewerApp::frontCamera() const { return anatomicalCamera(opt_.settings.camera, axes_); }

void ViewerApp::resetView() {
  settings_.camera = frontCamera();
  pose_ = TrackerPose{};
}

void ViewerApp::pollWorker() {
  scene_ = worker_->scene();
  if (scene_.version != sceneVersion_) {  // a volume was opened: show it with its preset
    sceneVersion_ = scene_.version;
    tf_ = scene_.defaultTf;
    ++tfVersion_;
    tfEditor_.selected = tfEditor_.dragging = -1;
    opening_ = false;
    selectPreset(tfEditor_, scene_.defaultTfName);
    undo_ = UndoHistory();  // the edits were of the old volume
    axes_ = patientAxes(scene_.placement);  // the new volume opens in its own front view
    resetView();
    recent_.add(scene_.spec);
    if (const std::string w = recent_.save(); !w.empty()) message_ = w;
  }
  if (scene_.cancelVersion != cancelVersion_) {  // an open cancelled: the volume shown stayed
    cancelVersion_ = scene_.cancelVersion;
    message_ = scene_.cancelMessage;
    opening_ = false;
  }
  if (movie_ && movie_->finished) {
    message_ = movie_->message();
    movie_.reset();
  }
  if (scene_.stillVersion != stillVersion_) {
    stillVersion_ = scene_.stillVersion;
    message_ = scene_.stillMessage;
  }
  if (scene_.errorVersion != errorVersion_) {
    errorVersion_ = scene_.errorVersion;
    opening_ = false;
  }
}

void ViewerApp::drawPanels(float width, float height) {
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(width, height));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus;
  ImGui::Begin("tcvol##panels", nullptr, flags);
  ImGui::TextUnformatted("tcvol view");
  ImGui::SameLine();
  ImGui::TextDisabled("%s", scene_.spec.c_str());
  if (ImGui::BeginTabBar("##tabs")) {
    for (int i = 0; i < kTabCount; ++i) {
      const bool open = ImGui::BeginTabItem(kTabLabels[i], nullptr, selectTab_ == i ? ImGuiTabItemFlags_SetSelected : 0);
      noteItem((std::string("tab.") + kTabs[i]).c_str());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", kTabTips[i]);
      if (!open) continue;
      switch (i) {
        case 0:
          if (DrawTrackerPanel(trackerPanel_, pose_)) isPlaying_ = false;
          break;
        case 1: DrawBudgetPanel(budgetPanel_, settings_, report_.get(), {scene_.levels, scene_.idle, scene_.refineProgress}); break;
        case 2:
          if (DrawTfEditor(tfEditor_, tf_, scene_.histogram)) ++tfVersion_;
          break;
        case 3: {
          DataPanelActions act;
          if (DrawDataPanel(dataPanel_, scene_, opening_, recent_.entries(), act)) openVolume(act.open);
          if (act.cancel) worker_->cancelOpen(volumeVersion_);
          break;
        }
        case 4: {
          ViewPanelActions act;
          PathStatus ps{recording_, isPlaying_, recorded_.frames.size(), playFrame_, playing_.frames.size()};
          ps.movieRunning = movie_ != nullptr;
          ps.movieDone = movie_ ? movie_->done.load() : 0;
          ps.movieTotal = movie_ ? movie_->total.load() : 0;
          ps.mp4 = videoBuilt();
          DrawViewPanel(viewPanel_, settings_, renderScale_, ps, act);
          if (act.reset) resetView();
          if (act.screenshot) {
            if (viewPanel_.withPanels) screenshotRequest_ = "*";
            else requestImage(nextScreenshotName(), viewPanel_.imageScale);
          }
          if (act.toggleRecord) {
            recording_ = !recording_;
            if (recording_) recorded_.frames.clear();
          }
          if (act.savePath) {
            try {
              recorded_.save(viewPanel_.pathFile, "recorded by tcvol view");
              message_ = std::string("saved ") + viewPanel_.pathFile;
            } catch (const std::exception& e) {
              message_ = e.what();
            }
          }
          if (act.playPath) {
            try {
              playing_ = CameraPath::load(viewPanel_.pathFile);
              isPlaying_ = true;
              playFrame_ = 0;
            } catch (const std::exception& e) {
              message_ = e.what();
            }
          }
          if (act.stopPlay) isPlaying_ = false;
          if (act.movie) requestMovie(viewPanel_.pathFile, nextMovieName(viewPanel_.movieMp4), viewPanel_.imageScale);
          if (act.cancelMovie && movie_) movie_->cancel = true;
          break;
        }
        case 5: {
          const Camera cam = Camera::make(applyTracker(settings_.camera, pose_, renderW_, renderH_), scene_.halfExtent, 16, 16);
          DrawClipPanel(clipPanel_, settings_, scene_.halfExtent, cam.w);
          break;
        }
        case 6: DrawHelpPanel(); break;
      }
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  selectTab_ = -1;
  ImGui::End();
}

void ViewerApp::openVolume(const std::string& spec) {
  openSpec_ = spec;
  ++volumeVersion_;
  opening_ = true;
}

void ViewerApp::dropFiles(const std::vector<std::string>& paths) {
  if (paths.empty()) return;
  openVolume(paths.front());
  message_ = "opening " + paths.front() + (paths.size() > 1 ? " (the first of the files dropped)" : "");
}

UndoState ViewerApp::undoState() const {
  return {settings_.camera, pose_, tf_.points()};
}

void ViewerApp::restore(const UndoState& s) {
  settings_.camera = s.camera;
  pose_ = s.pose;
  if (!sameUndoState(undoState(), s)) {
    tf_ = TransferFunction(s.tf);
    ++tfVersion_;
    tfEditor_.selected = tfEditor_.dragging = -1;
  }
  isPlaying_ = false;
}

void ViewerApp::handleShortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  std::vector<int> presses;
  std::swap(presses, keyPresses_);
  if (io.WantCaptureKeyboard || io.WantTextInput) return;
  // A window reports every press through its key callback (a tap shorter than a frame
  // included); scripted runs set the keys' state frame by frame.
  auto pressed = [&](int key) {
    return keyQueue_ ? std::find(presses.begin(), presses.end(), key) != presses.end() : ImGui::IsKeyPressed(key, false);
  };
  CameraParams& c = settings_.camera;
  if (pressed(GLFW_KEY_Z) && io.KeyCtrl) {  // Ctrl+Z undo, Ctrl+Shift+Z redo
    if (auto s = io.KeyShift ? undo_.redo() : undo_.undo()) restore(*s);
    else message_ = io.KeyShift ? "nothing to redo" : "nothing to undo";
    return;
  }
  if (pressed(GLFW_KEY_R)) resetView();
  if (ImGui::IsKeyPressed(GLFW_KEY_LEFT)) c.azimuth -= 5;
  if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT)) c.azimuth += 5;
  if (ImGui::IsKeyPressed(GLFW_KEY_UP)) c.elevation = std::min(90.0, c.elevation + 5);
  if (ImGui::IsKeyPressed(GLFW_KEY_DOWN)) c.elevation = std::max(-90.0, c.elevation - 5);
  if (ImGui::IsKeyPressed(GLFW_KEY_EQUAL)) c.zoom = std::min(50.0, c.zoom * 1.1);
  if (ImGui::IsKeyPressed(GLFW_KEY_MINUS)) c.zoom = std::max(0.05, c.zoom / 1.1);
  if (pressed(GLFW_KEY_S)) settings_.shading = !settings_.shading;
  if (pressed(GLFW_KEY_1)) settings_.stereo = StereoMode::Off;
  if (pressed(GLFW_KEY_2)) settings_.stereo = StereoMode::Anaglyph;
  if (pressed(GLFW_KEY_3)) settings_.stereo = StereoMode::SideBySide;
  if (pressed(GLFW_KEY_P)) {
    if (ImGui::GetIO().KeyShift) screenshotRequest_ = "*";  // the window, panels included
    else requestImage(nextScreenshotName(), viewPanel_.imageScale);
  }
  if (pressed(GLFW_KEY_C)) {
    recording_ = !recording_;
    if (recording_) recorded_.frames.clear();
    message_ = recording_ ? "recording the camera path" : "recorded " + std::to_string(recorded_.frames.size()) + " frames";
  }
  if (pressed(GLFW_KEY_V)) {
    if (!recorded_.frames.empty()) {
      playing_ = recorded_;
      isPlaying_ = true;
      playFrame_ = 0;
    } else {
      message_ = "no recorded path to play (C records)";
    }
  }
  if (pressed(GLFW_KEY_F1)) selectTab_ = kTabCount - 1;  // help, the last tab
  if (pressed(GLFW_KEY_F2)) showPanels_ = !showPanels_;
  if (pressed(GLFW_KEY_O)) showOverlays_ = !showOverlays_;
  if (pressed(GLFW_KEY_Q) || pressed(GLFW_KEY_ESCAPE)) quit_ = true;
}

void ViewerApp::updatePath() {
  if (!isPlaying_) return;
  if (playFrame_ >= playing_.frames.size()) {
    if (viewPanel_.loop && !playing_.frames.empty()) playFrame_ = 0;
    else {
      isPlaying_ = false;
      return;
    }
  }
  ++playFrame_;
}

// Sends the snapshot when it (or the interaction state) changed. Synchronous runs wait for
// the job, or, when nothing changed, until the worker has refined as far as it goes, so
// that a scripted screenshot of a still view shows the full-quality image.
void ViewerApp::submit(bool sync, bool held) {
  settings_.camera = sanitized(settings_.camera);  // the pose and zoom stay finite (renderer/camera.h)
  pose_ = sanitized(pose_);
  Settings snap = settings_;
  snap.width = renderW_;
  snap.height = renderH_;
  if (!budgetPanel_.timeCritical) snap.budgetMs = 0;
  if (isPlaying_ && playFrame_ > 0) snap.camera = playing_.frames[playFrame_ - 1];
  else snap.camera = applyTracker(settings_.camera, pose_, renderW_, renderH_);
  if (recording_) recorded_.frames.push_back(snap.camera);
  RenderJob job;
  job.settings = snap;
  job.tfVersion = tfVersion_;
  job.volumeSpec = openSpec_;
  job.volumeVersion = volumeVersion_;
  // The image changes with this job (what the worker renders anew for, view/render_worker.h).
  const bool imageChanges = !lastSent_ || !sameImage(job.settings, lastSent_->settings) ||
                            job.tfVersion != lastSent_->tfVersion || job.volumeVersion != lastSent_->volumeVersion;
  heldChanged_ = held && (heldChanged_ || imageChanges);
  job.interacting = isPlaying_ || heldChanged_;
  if (lastSent_ && sameRequest(job, *lastSent_)) {
    if (sync && !worker_->waitSettled(60)) message_ = "render still running after 60 s";
    return;
  }
  job.id = ++submittedId_;
  job.tf = std::make_shared<TransferFunction>(tf_);
  lastSent_ = job;
  worker_->submit(std::move(job));
  if (sync && !worker_->waitFor(submittedId_, 60)) message_ = "render still running after 60 s";
}

// The newest finished frame, if any: onto the texture, into the budget panel and the log.
void ViewerApp::showFrame() {
  if (!worker_->takeFrame(frame_)) return;
  texture_.upload(frame_);
  if (!report_) report_ = std::make_unique<FrameReport>();
  report_->stats = frame_.stats;
  report_->settings = frame_.settings;
  report_->kind = frame_.kind;
  report_->final = frame_.final;
  report_->downsample = frame_.downsample;
  report_->expectedError = frame_.expectedError;
  report_->width = frame_.width;
  report_->height = frame_.height;
  recordFrameTime(budgetPanel_, frame_.stats.ms);
  nlohmann::json e = frameJson(frame_.stats);
  e["ui_frame"] = frameCount_;
  e["job"] = frame_.jobId;
  e["seq"] = frame_.seq;  // the worker's frame count: refinement pieces shown in between are skipped
  e["kind"] = frameKindName(frame_.kind);
  e["size"] = {frame_.width, frame_.height};
  e["final"] = frame_.final;
  e["budget_ms"] = frame_.settings.budgetMs;
  e["step"] = frame_.settings.effectiveStep();
  e["downsample"] = frame_.downsample;
  e["expected_error"] = frame_.expectedError;
  e["image_region"] = frame_.settings.imageRegion;
  e["pieces"] = frame_.pieces;
  e["prepared"] = frame_.prepared;
  frameLog_.push_back(std::move(e));
  constexpr std::size_t kLogFrames = 1000;
  if (frameLog_.size() > kLogFrames) frameLog_.erase(frameLog_.begin());
}

void ViewerApp::frame(int w, int h, bool sync) {
  beginWidgetFrame(&rects_);
  windowW_ = w;
  windowH_ = h;
  pollWorker();
  const float side = showPanels_ ? std::min(290.f * uiScale_, std::floor(0.5f * w)) : 0.f;
  view_ = {side, 0, static_cast<float>(w), static_cast<float>(h)};
  noteRect("view", view_);
  if (side > 0) drawPanels(side, static_cast<float>(h));

  renderW_ = std::max(16, static_cast<int>(std::lround((view_.x1 - view_.x0) * renderScale_)));
  renderH_ = std::max(16, static_cast<int>(std::lround((view_.y1 - view_.y0) * renderScale_)));
  bool reset = false;
  HandleClipDrag(clipPanel_, settings_, view_, scene_.halfExtent);  // Ctrl+drag: the active clip plane
  if (!clipPanel_.dragging && HandleViewInput(viewInput_, settings_.camera, pose_, view_, renderScale_, reset)) isPlaying_ = false;
  if (reset) resetView();
  handleShortcuts();
  updatePath();
  // A control held with the mouse (a view drag, a pad, a slider) that has changed the image
  // since it was pressed, or a path playing: the view is moving even in a frame where it
  // did not change, so the worker does not refine. A press that changes nothing (a tab, a
  // button, a click in the view without a drag) is no interaction: the idle image stays.
  const bool held = viewInput_.dragButton >= 0 || clipPanel_.dragging || (ImGui::IsAnyItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left));
  submit(sync, held);
  // One undo step per edit: recorded once no control is held (a drag is one step).
  if (!held && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) undo_.record(undoState());
  if (!imageRequests_.empty() && lastSent_) {
    for (auto& [path, scale] : imageRequests_) {
      StillRequest r;
      r.settings = scaleStill(lastSent_->settings, scale);
      r.tf = lastSent_->tf;
      r.path = path;
      worker_->requestStill(std::move(r));
    }
    imageRequests_.clear();
    if (sync && !worker_->waitSettled(60)) message_ = "render still running after 60 s";
  }
  sendMovies(sync);
  if (sync) pollWorker();  // a volume opened during this frame's render shows its error now
  showFrame();
  ++frameCount_;
  ImDrawList* bg = ImGui::GetBackgroundDrawList();
  bg->AddRectFilled(ImVec2(view_.x0, view_.y0), ImVec2(view_.x1, view_.y1), IM_COL32(0, 0, 0, 255));
  const WidgetRect shown = texture_.draw(bg, view_);
  noteRect("image", shown);
  if (showOverlays_ && !texture_.empty() && frame_.settings.stereo == StereoMode::Off) {
    OverlayInput ov;
    ov.axes = axes_;
    ov.camera = frame_.settings.camera;
    ov.renderWidth = frame_.width;
    ov.renderHeight = frame_.height;
    ov.halfExtent = scene_.halfExtent;
    ov.tf = &tf_;
    ov.windowLo = scene_.windowLo;
    ov.windowHi = scene_.windowHi;
    DrawOverlays(bg, shown, ov);
  }
  // Status lines at the foot of the view (they never move the panels' layout).
  float y = view_.y1 - 18;
  const float wrap = view_.x1 - view_.x0 - 12;
  auto status = [&](const std::string& text, ImU32 colour, const char* widget) {
    const ImVec2 size = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap);
    y -= size.y - ImGui::GetTextLineHeight();
    bg->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(view_.x0 + 6, y), colour, text.c_str(), nullptr, wrap);
    noteRect(widget, {view_.x0 + 6, y, view_.x0 + 6 + size.x, y + size.y});
    y -= ImGui::GetTextLineHeightWithSpacing();
  };
  if (!scene_.openStage.empty()) {
    char line[160];
    if (scene_.openProgress >= 0) std::snprintf(line, sizeof line, "opening: %s %.0f%%", scene_.openStage.c_str(), 100 * scene_.openProgress);
    else std::snprintf(line, sizeof line, "opening: %s ...", scene_.openStage.c_str());
    status(line, IM_COL32(200, 200, 120, 255), "progress");
  }
  if (!scene_.error.empty()) status("error: " + scene_.error, IM_COL32(255, 100, 100, 255), "error");
  if (!message_.empty()) status(message_, IM_COL32(200, 200, 200, 255), "message");
  if (isPlaying_ || recording_) {
    char line[96];
    if (isPlaying_) std::snprintf(line, sizeof line, "playing path %zu / %zu", playFrame_, playing_.frames.size());
    else std::snprintf(line, sizeof line, "recording %zu", recorded_.frames.size());
    status(line, IM_COL32(240, 90, 90, 255), "path");
  }
  if (screenshotRequest_ == "*") {
    screenshotRequest_ = nextScreenshotName();
    message_ = "screenshot " + screenshotRequest_;
  }
}

// tcvol-view-NNN.png, the first not taken (never overwrites a file).
std::string ViewerApp::nextScreenshotName() {
  namespace fs = std::filesystem;
  std::string name;
  do {
    char buf[64];
    std::snprintf(buf, sizeof buf, "tcvol-view-%03d.png", ++screenshotCounter_);
    name = buf;
  } while (fs::exists(name) && screenshotCounter_ < 999);
  return name;
}

std::string ViewerApp::nextMovieName(bool mp4) {
  namespace fs = std::filesystem;
  for (int i = 1; i < 1000; ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "tcvol-movie-%03d%s", i, mp4 ? ".mp4" : "");
    if (!fs::exists(fs::symlink_status(buf))) return buf;
  }
  return "tcvol-movie-999";  // taken too: the movie says so (never overwritten)
}

void ViewerApp::requestMovie(const std::string& pathFile, const std::string& out, double scale) {
  movieRequests_.push_back({pathFile, out, scale});
}

// The movies asked for this frame, each as the render worker's still request (frames of
// the path at the view's settings, scaled like a screenshot: view/render_worker.h).
void ViewerApp::sendMovies(bool sync) {
  if (movieRequests_.empty() || !lastSent_) return;
  std::vector<MovieAsk> asks;
  std::swap(asks, movieRequests_);
  for (const MovieAsk& a : asks) {
    if (movie_) {
      message_ = "a movie is being written; cancel it first";
      continue;
    }
    try {
      checkMovieOutput(a.out);
      const CameraPath path = CameraPath::load(a.pathFile);
      StillRequest r;
      const Settings view = scaleStill(lastSent_->settings, a.scale);
      r.movieFrames = movieFrames(path, view, static_cast<double>(view.width) / lastSent_->settings.width);
      r.tf = lastSent_->tf;
      r.path = a.out;
      r.movie = std::make_shared<MovieProgress>();
      r.movie->total = static_cast<int>(r.movieFrames.size());
      movie_ = r.movie;
      message_ = "writing the movie " + a.out;
      worker_->requestStill(std::move(r));
    } catch (const std::exception& e) {
      message_ = e.what();
    }
  }
  // A movie takes as long as its frames: synchronous runs wait for it (up to 10 minutes).
  if (sync && movie_ && !worker_->waitSettled(600)) message_ = "movie still running after 600 s";
}

bool ViewerApp::reached(const std::string& state, int frames) const {
  const bool shown = report_ != nullptr;
  if (state == "levels") return shown && !opening_ && scene_.openStage.empty() && scene_.prepared;
  if (state == "idle") return shown && scene_.idle;
  if (state != "steady" || frames < 1 || frameLog_.size() < static_cast<std::size_t>(frames)) return false;
  const double budget = budgetPanel_.timeCritical ? settings_.budgetMs : 0;
  const nlohmann::json& last = frameLog_.back();
  for (std::size_t i = frameLog_.size() - frames; i < frameLog_.size(); ++i) {
    const nlohmann::json& e = frameLog_[i];
    if (!e["prepared"].get<bool>() || e["budget_ms"].get<double>() != budget || e["level"] != last["level"] ||
        e["step"] != last["step"] || e["downsample"] != last["downsample"])
      return false;
  }
  return true;
}

void ViewerApp::settle() {
  if (!worker_->waitSettled(60)) message_ = "render still running after 60 s";
  pollWorker();
  showFrame();
}

std::string ViewerApp::recordedText() const {
  if (opt_.record.empty()) return "";
  return recorded_.text("recorded by tcvol view (" + scene_.spec + ")");
}

std::string ViewerApp::stateText(int frames) const {
  nlohmann::json j;
  j["frames"] = frames;
  {  // what --restore reads back (view/session_state.h)
    SessionState session;
    session.volume = scene_.spec;
    session.settings = settings_;
    session.pose = pose_;
    session.tf = tf_.points();
    session.renderScale = renderScale_;
    session.timeCritical = budgetPanel_.timeCritical;
    session.windowWidth = windowW_;
    session.windowHeight = windowH_;
    j["session"] = sessionJson(session);
  }
  j["window"] = {windowW_, windowH_};
  j["volume"] = scene_.spec;
  j["dims"] = {scene_.nx, scene_.ny, scene_.nz};
  j["value_window"] = {scene_.windowLo, scene_.windowHi};
  j["error"] = scene_.error;
  j["message"] = message_;
  Settings snap = settings_;
  snap.width = renderW_;
  snap.height = renderH_;
  j["settings"] = settingsJson(snap);
  j["base_camera"] = {{"azimuth", settings_.camera.azimuth}, {"elevation", settings_.camera.elevation},
                      {"roll", settings_.camera.roll},       {"zoom", settings_.camera.zoom},
                      {"pan_x", settings_.camera.panX},      {"pan_y", settings_.camera.panY}};
  j["tracker"] = {{"x", pose_.x}, {"y", pose_.y}, {"z", pose_.z}, {"yaw", pose_.yaw}, {"pitch", pose_.pitch}, {"roll", pose_.roll}};
  const CameraParams c = applyTracker(settings_.camera, pose_, renderW_, renderH_);
  j["camera"] = {{"azimuth", c.azimuth}, {"elevation", c.elevation}, {"roll", c.roll},
                 {"zoom", c.zoom},       {"pan_x", c.panX},          {"pan_y", c.panY}};
  j["render_scale"] = renderScale_;
  j["overlays"] = showOverlays_;
  j["patient_space"] = patientSpaceName(scene_.placement.space);
  j["tf"] = nlohmann::json::array();
  for (auto& p : tf_.points()) j["tf"].push_back({p.v, p.r, p.g, p.b, p.a});
  j["time_critical"] = budgetPanel_.timeCritical;
  j["levels"] = scene_.levels;
  j["ready_levels"] = scene_.readyLevels;
  j["open_phases"] = scene_.openPhases;  // of the last open, in order
  j["recent_files"] = recent_.entries();
  j["idle"] = scene_.idle;
  j["shown_frame"] = frame_.seq;
  j["shown_job"] = frame_.jobId;
  j["submitted_frame"] = submittedId_;
  if (report_) j["last_frame"] = frameJson(report_->stats);
  j["frame_log"] = frameLog_;
  j["recorded_frames"] = recorded_.frames.size();
  j["widgets"] = nlohmann::json::object();
  for (auto& [name, r] : rects_) j["widgets"][name] = {r.x0, r.y0, r.x1, r.y1};
  // A file name that is not UTF-8 (a volume's, a path's) is written with U+FFFD in its place.
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + '\n';
}

}  // namespace tcvol::ui
