#pragma once
// The viewer's state and one UI frame, shared by the window and the headless path: the
// panels (plain state structs drawn by Draw...() functions), the mouse in the view, the
// shortcuts, camera paths; then one Settings snapshot a frame for the render worker and
// the newest finished frame on screen.
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "io/camera_path.h"
#include "view/movie.h"
#include "view/orientation.h"
#include "view/recent_files.h"
#include "view/undo_history.h"
#include "view/tracker.h"
#include "view/view_options.h"
#include "ui/budget_panel.h"
#include "ui/clip_panel.h"
#include "ui/data_panel.h"
#include "view/render_worker.h"
#include "ui/tf_editor.h"
#include "ui/tracker_panel.h"
#include "ui/view_input.h"
#include "ui/view_panel.h"
#include "ui/view_texture.h"
#include "ui/widget_rects.h"

namespace tcvol::ui {

class ViewerApp {
 public:
  // Opens the volume of `opt` (throws Error for a bad one: the command line's mistake).
  explicit ViewerApp(const ViewOptions& opt);
  ~ViewerApp();  // a movie being written is cancelled (it leaves nothing), then the worker ends

  // One UI frame between ImGui::NewFrame() and ImGui::Render(), for a display of w x h.
  // `sync`: wait (up to a minute) for this frame's render before showing it.
  void frame(int w, int h, bool sync);
  bool quitRequested() const { return quit_; }
  void requestQuit() { quit_ = true; }
  // A screenshot asked for by a key or a button ("" if none); the loop writes it.
  std::string takeScreenshotRequest();
  // The rendered image alone at `scale` times the render size, offscreen at full quality
  // (view/render_worker.h StillRequest), written to `path` once this frame's job is sent.
  void requestImage(const std::string& path, double scale) { imageRequests_.emplace_back(path, scale); }
  // A movie of the camera path file `pathFile` (view/movie.h): every frame at full quality at
  // `scale` times the render size, to `out` (a new folder, or FILE.mp4), rendered on the
  // render thread once this frame's job is sent; the View panel shows its progress.
  void requestMovie(const std::string& pathFile, const std::string& out, double scale);
  // Files dropped on the window (or by the events file's `drop`): the first is opened like
  // the data panel's open (the old volume stays if it fails).
  void dropFiles(const std::vector<std::string>& paths);
  void setUiScale(float s) { uiScale_ = s; }  // HiDPI: the panels' width follows the font
  void setMessage(const std::string& m) { message_ = m; }
  // A key press from the window's key callback: shortcuts then come from these presses, so
  // a tap released before the next frame still counts.
  void noteKeyPress(int key) {
    keyQueue_ = true;
    keyPresses_.push_back(key);
  }
  // Nothing is moving, refining, opening or playing: the window may wait for events.
  bool still() const {
    return scene_.idle && scene_.openStage.empty() && !isPlaying_ && imageRequests_.empty() && viewInput_.dragButton < 0 &&
           !movie_;
  }
  // Whether the viewer is in a state an events file waits for (view/view_events.h):
  // "levels", "idle" or "steady" with `frames` (the last `frames` frames shown rendered at
  // the current budget with one choice: level, step and image sampling, each planned with
  // every level ready and the calibration adopted, so never a choice made before them).
  bool reached(const std::string& state, int frames) const;
  // Widget rectangles of the frame drawn last.
  const WidgetRects& rects() const { return rects_; }
  // Waits (up to a minute) until the worker has done what it was asked (an open in flight,
  // refinement) and takes its outcome, so that the state written next is well defined.
  void settle();
  // The final state (settings, pose, volume, error, TF, widgets) as JSON text.
  std::string stateText(int frames) const;
  // End of the session: the --record path's text ("" if none was asked for).
  std::string recordedText() const;
  std::size_t recordedFrames() const { return recorded_.frames.size(); }
  RenderWorker& worker() { return *worker_; }

 private:
  void pollWorker();
  void drawPanels(float width, float height);
  void handleShortcuts();
  void resetView();
  CameraParams frontCamera() const;
  std::string nextScreenshotName();
  std::string nextMovieName(bool mp4);  // tcvol-movie-NNN[.mp4], the first not taken
  void sendMovies(bool sync);
  void updatePath();
  // held: a control is held with the mouse (it counts as interaction once it changed the image).
  void submit(bool sync, bool held);
  void showFrame();
  void openVolume(const std::string& spec);
  UndoState undoState() const;
  void restore(const UndoState& s);

  ViewOptions opt_;
  Settings settings_;  // the user's settings; settings_.camera is the mouse-driven base camera
  TrackerPose pose_;
  TransferFunction tf_;
  std::uint64_t tfVersion_ = 1, volumeVersion_ = 0, sceneVersion_ = 1, errorVersion_ = 0;
  std::string openSpec_;
  bool opening_ = false;
  SceneInfo scene_;
  double renderScale_ = 1;
  int renderW_ = 0, renderH_ = 0, windowW_ = 0, windowH_ = 0;
  WidgetRect view_;

  TrackerPanelState trackerPanel_;
  BudgetPanelState budgetPanel_;
  TfEditorState tfEditor_;
  DataPanelState dataPanel_;
  ViewPanelState viewPanel_;
  ClipPanelState clipPanel_;
  ViewInputState viewInput_;
  int selectTab_ = 0;  // tab to select next frame, -1: none
  bool showPanels_ = true;
  bool showOverlays_ = true;  // patient axes, scale bar, colour bar (O)
  PatientAxes axes_;          // of the volume shown

  CameraPath recorded_, playing_;
  bool recording_ = false, isPlaying_ = false;
  std::size_t playFrame_ = 0;

  std::unique_ptr<RenderWorker> worker_;
  std::uint64_t submittedId_ = 0;
  std::optional<RenderJob> lastSent_;  // the job last sent (sameRequest: send again when it differs)
  bool heldChanged_ = false;  // the control held now has changed the image since it was pressed
  RenderedFrame frame_;
  int frameCount_ = 0;           // UI frames drawn
  nlohmann::json frameLog_;      // the frames shown, newest last (capped): --state writes it
  std::unique_ptr<FrameReport> report_;
  ViewTexture texture_;
  WidgetRects rects_;

  std::string message_, screenshotRequest_;
  std::vector<std::pair<std::string, double>> imageRequests_;
  struct MovieAsk {
    std::string pathFile, out;
    double scale = 1;
  };
  std::vector<MovieAsk> movieRequests_;
  std::shared_ptr<MovieProgress> movie_;  // the movie being rendered (null: none)
  std::vector<int> keyPresses_;
  UndoHistory undo_;
  bool keyQueue_ = false;
  float uiScale_ = 1;
  std::uint64_t stillVersion_ = 0;
  std::uint64_t cancelVersion_ = 0;
  RecentFiles recent_;  // the files opened last (the data panel), kept between sessions
  int screenshotCounter_ = 0;
  bool quit_ = false;
};

}  // namespace tcvol::ui
