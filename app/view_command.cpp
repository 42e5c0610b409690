// tcvol view: the interactive viewer (ui/viewer.h); here only its options.
#include <sstream>

#include "app/commands.h"
#include "renderer/atomic_file.h"
#include "view/session_state.h"
#include "view/view_options.h"
#ifdef TCVOL_HAVE_UI
#include "ui/viewer.h"
#endif

namespace tcvol {

Command addViewCommand(CLI::App& app) {
  struct State {
    ViewOptions view;
    std::string file, size, mode, stereo = "off", restore;
    ClipText clip;
  };
  auto st = std::make_shared<State>();
  auto* view = app.add_subcommand("view", "interactive viewer: window (GLFW) or --headless (OSMesa) with screenshots");
  view->add_option("file", st->file, "volume file or builtin:NAME (same as --volume)");
  addSceneOptions(*view, st->view.scene, false);
  addSettingsOptions(*view, st->view.settings, st->size, st->mode);
  addClipOptions(*view, st->clip);
  view->get_option("--size")->description("window size WxH (default 1024x640); the render follows the view")->default_str("1024x640");
  view->add_option("--render-scale", st->view.renderScale, "render size / view size, (0, 1]")->check(CLI::Range(0.05, 1.0));
  view->add_option("--stereo", st->stereo, "off | anaglyph | side-by-side")->check(CLI::IsMember({"off", "anaglyph", "side-by-side"}));
  view->add_option("--eye-separation", st->view.settings.eyeSeparation, "stereo eye separation (degrees of azimuth)");
  view->add_flag("--headless", st->view.headless, "render offscreen with OSMesa (no display)");
  view->add_option("--frames", st->view.frames, "run N frames then exit (0: until closed)")->check(CLI::Range(0, 1000000));
  view->add_option("--screenshot", st->view.screenshot, "write a PNG of the window after the last frame");
  view->add_option("--events", st->view.events, "scripted input file (docs/viewer.md)");
  view->add_option("--state", st->view.state, "write the final UI state as JSON (its \"session\" is what --restore reads)");
  view->add_option("--restore", st->restore,
                   "start from a state file's session (volume, TF, camera, tracker, settings, render scale, window); "
                   "it replaces those flags");
  view->add_option("--play", st->view.play, "replay a camera path (assets/paths/*.path)");
  view->add_option("--record", st->view.record, "record the camera of every frame to a path file");
  view->add_option("--panel", st->view.panel, "panel shown first")
      ->check(CLI::IsMember({"tracker", "budget", "tf", "data", "view", "clip", "help"}));
  view->add_flag("!--no-overlays", st->view.overlays, "start without the patient axes, scale bar and colour bar (O toggles)");
  view->add_flag("--sync", st->view.sync, "wait for each frame's render (scripted runs)");
  return {view, [st, view]() -> int {
            ViewOptions v = st->view;
            if (!st->file.empty()) v.scene.volume = st->file;
            Settings& s = v.settings;
            applySettingsText(s, st->size, st->mode);
            applyClipText(s, st->clip);
            if (!st->size.empty()) {
              v.windowWidth = s.width;
              v.windowHeight = s.height;
            }
            if (v.windowWidth < 64 || v.windowHeight < 64) throw Error("the window must be at least 64x64");
            if (view->get_option("--budget")->count() == 0) s.budgetMs = kViewerBudgetMs;
            // The viewer's own defaults (docs/viewer.md): shaded, the window from the data.
            if (view->get_option("--shading")->count() == 0) s.shading = true;
            v.scene.dataWindow = true;
            v.scene.rightHanded = true;
            s.stereo = parseStereoMode(st->stereo.c_str());
            if (!st->restore.empty()) {  // view/session_state.h: every value checked there
              const SessionState session = loadSessionState(st->restore);
              v.scene.volume = session.volume;
              v.scene.tf.clear();
              v.settings = session.settings;
              v.renderScale = session.renderScale;
              v.windowWidth = session.windowWidth;
              v.windowHeight = session.windowHeight;
              v.tf = session.tf;
              v.pose = session.pose;
              v.timeCritical = session.timeCritical;
            }
            for (const std::string* p : {&v.screenshot, &v.state, &v.record})  // before the session
              if (!p->empty()) checkWritable(*p);
#ifdef TCVOL_HAVE_UI
            return runViewer(v);
#else
            throw Error("this tcvol was built without the viewer (TCVOL_BUILD_UI=OFF)");
#endif
          }};
}

}  // namespace tcvol
