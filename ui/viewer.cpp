#include "ui/viewer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <thread>

#include "ui/gl.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "renderer/atomic_file.h"
#include "view/scene.h"
#include "renderer/image.h"
#include "ui/offscreen_context.h"
#include "ui/script_player.h"
#include "ui/viewer_app.h"

namespace tcvol {

namespace {

using ui::ScriptPlayer;
using ui::ViewerApp;

// The current framebuffer (w x h) as an image, top row first.
Image readFramebuffer(int w, int h) {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * 4);
  GLint lastAlign = 0;
  glGetIntegerv(GL_PACK_ALIGNMENT, &lastAlign);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glFinish();
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glPixelStorei(GL_PACK_ALIGNMENT, lastAlign);
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* s = &px[(static_cast<std::size_t>(h - 1 - y) * w + x) * 4];
      float* d = img.pixel(x, y);
      for (int c = 0; c < 4; ++c) d[c] = s[c] / 255.f;
    }
  return img;
}

void writeScreenshot(const std::string& path, int w, int h) {
  writeImageAtomically(readFramebuffer(w, h), path, false);
  std::printf("screenshot: %s\n", path.c_str());
}

// Keys ImGui itself reads (text fields, tables), as the GLFW backend maps them.
void mapKeys(ImGuiIO& io) {
  const std::pair<ImGuiKey, int> keys[] = {
      {ImGuiKey_Tab, GLFW_KEY_TAB},          {ImGuiKey_LeftArrow, GLFW_KEY_LEFT},   {ImGuiKey_RightArrow, GLFW_KEY_RIGHT},
      {ImGuiKey_UpArrow, GLFW_KEY_UP},        {ImGuiKey_DownArrow, GLFW_KEY_DOWN},   {ImGuiKey_PageUp, GLFW_KEY_PAGE_UP},
      {ImGuiKey_PageDown, GLFW_KEY_PAGE_DOWN}, {ImGuiKey_Home, GLFW_KEY_HOME},        {ImGuiKey_End, GLFW_KEY_END},
      {ImGuiKey_Insert, GLFW_KEY_INSERT},     {ImGuiKey_Delete, GLFW_KEY_DELETE},    {ImGuiKey_Backspace, GLFW_KEY_BACKSPACE},
      {ImGuiKey_Space, GLFW_KEY_SPACE},       {ImGuiKey_Enter, GLFW_KEY_ENTER},      {ImGuiKey_Escape, GLFW_KEY_ESCAPE},
      {ImGuiKey_KeyPadEnter, GLFW_KEY_KP_ENTER}, {ImGuiKey_A, GLFW_KEY_A}, {ImGuiKey_C, GLFW_KEY_C},
      {ImGuiKey_V, GLFW_KEY_V},               {ImGuiKey_X, GLFW_KEY_X},              {ImGuiKey_Y, GLFW_KEY_Y},
      {ImGuiKey_Z, GLFW_KEY_Z}};
  for (auto& [k, code] : keys) io.KeyMap[k] = code;
}

// ImGui's allocations go through malloc and use the result unchecked: out of memory, a
// null pointer would crash (under ulimit -v, inside the font atlas). Throwing instead
// reaches runMain's one-line "out of memory".
void* imguiAlloc(std::size_t n, void*) {
  if (void* p = std::malloc(n)) return p;
  throw std::bad_alloc();
}
void imguiFree(void* p, void*) { std::free(p); }

// What both loops share: the app, the script, the frame count and the screenshots.
struct Session {
  const ViewOptions& opt;
  ViewerApp app;
  ScriptPlayer script;
  int frames;  // 0: until closed
  bool untilScriptEnds = false;  // headless without --frames: the script's end (its waits included)

  explicit Session(const ViewOptions& o) : opt(o), app(o), frames(o.frames) {
    if (!o.events.empty()) script = ScriptPlayer(ViewScript::load(o.events));
  }

  // Applies the script for frame f: the screenshots it asks for at the frame's end go to
  // `shots`, a resize to `resize` (called before the frame is laid out).
  template <class Resize>
  std::vector<std::string> input(int f, Resize&& resize) {
    ScriptPlayer::Actions act =
        script.apply(ImGui::GetIO(), f, app.rects(), [this](const ViewEvent& e) { return app.reached(e.text, e.count); });
    if (act.quit) app.requestQuit();
    for (auto& [file, scale] : act.images) app.requestImage(file, scale);
    for (auto& m : act.movies) app.requestMovie(m.cameraPath, m.text, m.scale);
    app.dropFiles(act.drops);
    if (act.width > 0) resize(act.width, act.height);
    return act.screenshots;
  }
  int frameCount() const { return untilScriptEnds ? std::max(script.lastFrame() + 2, 2) : frames; }
  bool done(int f) const { return app.quitRequested() || (frameCount() > 0 && f >= frameCount()); }

  // The last frame: the frame count's end or a scripted quit.
  void endFrame(int f, std::vector<std::string>& shots, int w, int h) {
    std::string key = app.takeScreenshotRequest();
    if (!key.empty()) shots.push_back(key);
    for (auto& s : shots) writeScreenshot(s, w, h);
    const bool last = (frameCount() > 0 && f + 1 == frameCount()) || app.quitRequested();
    if (last && !opt.screenshot.empty() && !screenshotTaken) {
      outputs.add(opt.screenshot, encodePng(readFramebuffer(w, h)));
      screenshotTaken = true;
    }
  }
  // The promised outputs (--screenshot, --record, --state) are written together, all or
  // none (renderer/atomic_file.h).
  void finish(int framesRun) {
    if (!opt.record.empty()) outputs.add(opt.record, app.recordedText());
    if (!opt.state.empty()) {
      app.settle();  // a window run does not wait for its frames: an open may still be running
      outputs.add(opt.state, app.stateText(framesRun));
    }
    outputs.commit();
    if (screenshotTaken) std::printf("screenshot: %s\n", opt.screenshot.c_str());
    if (!opt.record.empty()) std::printf("camera path: %s (%zu frames)\n", opt.record.c_str(), app.recordedFrames());
  }

  OutputSet outputs;
  bool screenshotTaken = false;
};

int runHeadless(const ViewOptions& opt) {
  int w = opt.windowWidth, h = opt.windowHeight;
  ui::OffscreenContext ctx(w, h);
  gl::load(&ui::OffscreenContext::getProc);
  IMGUI_CHECKVERSION();
  ImGui::SetAllocatorFunctions(imguiAlloc, imguiFree);
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
  io.DeltaTime = 1.f / 30;  // a fixed clock: double-clicks and key repeat are frame counts
  mapKeys(io);
  ImGui::StyleColorsDark();
  int f = 0;
  {
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) throw Error("the ImGui OpenGL 3 backend failed to start");
    try {
      Session s(opt);
      s.untilScriptEnds = s.frames == 0;
      for (; !s.done(f); ++f) {
        std::vector<std::string> shots = s.input(f, [&](int nw, int nh) {
          ctx.resize(nw, nh);
          w = nw;
          h = nh;
          io.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
        });
        ctx.requireHeadroom();
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        s.app.frame(w, h, true);
        ImGui::Render();
        ctx.requireHeadroom();  // the frame may have allocated (a new volume, levels)
        glViewport(0, 0, w, h);
        glClearColor(0.f, 0.f, 0.f, 1.f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        // No swap ends an offscreen frame: without this Mesa keeps every frame's commands
        // queued (about 130 KB a frame at 320x240, README.md "Reliability").
        glFinish();
        s.endFrame(f, shots, w, h);
      }
      s.finish(f);
    } catch (...) {
      ImGui_ImplOpenGL3_Shutdown();
      ImGui::DestroyContext();
      throw;
    }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
  std::printf("headless: %d frame(s) at %dx%d\n", f, w, h);
  return 0;
}

ViewerApp* gKeyApp = nullptr;  // the app the window's key callback reports to
void keyCallback(GLFWwindow* w, int key, int scancode, int action, int mods) {
  ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
  if (action == GLFW_PRESS && gKeyApp) gKeyApp->noteKeyPress(key);
}

void dropCallback(GLFWwindow*, int count, const char** paths) {
  if (!gKeyApp || count < 1) return;
  std::vector<std::string> files(paths, paths + count);
  gKeyApp->dropFiles(files);
}

void glfwError(int code, const char* what) { std::fprintf(stderr, "tcvol: GLFW error %d: %s\n", code, what); }

int runWindow(const ViewOptions& opt) {
  glfwSetErrorCallback(glfwError);
  if (!glfwInit()) throw Error("cannot open a window (GLFW could not start); try --headless");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  GLFWwindow* window = glfwCreateWindow(opt.windowWidth, opt.windowHeight, "tcvol view", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw Error("cannot open an OpenGL 3.3 core window; try --headless");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  int f = 0;
  try {
    gl::load([](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); });
    IMGUI_CHECKVERSION();
    ImGui::SetAllocatorFunctions(imguiAlloc, imguiFree);
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    // Double-clicks at a desktop's usual interval (GLFW does not report the system's).
    ImGui::GetIO().MouseDoubleClickTime = 0.5f;
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    // HiDPI: the window's content scale enlarges the font and every size of the style.
    float xscale = 1, yscale = 1;
    glfwGetWindowContentScale(window, &xscale, &yscale);
    const float uiScale = std::clamp(std::max(xscale, yscale), 1.f, 4.f);
    if (uiScale > 1) {
      ImGui::GetIO().FontGlobalScale = uiScale;
      ImGui::GetStyle().ScaleAllSizes(uiScale);
    }
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) throw Error("the ImGui OpenGL 3 backend failed to start");
    {
      Session s(opt);
      gKeyApp = &s.app;
      s.app.setUiScale(uiScale);
      glfwSetKeyCallback(window, keyCallback);  // after ImGui's own, which it forwards to
      glfwSetDropCallback(window, dropCallback);
      // New frames wake the loop; with nothing moving it sleeps until an event (or a
      // second: the worker's messages) instead of redrawing.
      s.app.worker().setFrameObserver([](const ui::RenderedFrame&) { glfwPostEmptyEvent(); });
      int busyFrames = 0;  // frames to draw after an event (ImGui settles hover and focus)
      for (; !s.done(f) && !glfwWindowShouldClose(window); ++f) {
        if (s.app.still() && busyFrames <= 0 && opt.events.empty()) {
          const auto t0 = std::chrono::steady_clock::now();
          glfwWaitEventsTimeout(1.0);
          if (std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(990)) busyFrames = 3;
        } else {
          glfwPollEvents();
          if (!s.app.still()) busyFrames = 3;
          else --busyFrames;
        }
        if (glfwGetWindowAttrib(window, GLFW_ICONIFIED)) {  // nothing to draw: do not spin
          glfwWaitEventsTimeout(0.1);
          --f;
          continue;
        }
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        // A scripted resize shows from the next frame on (the window system answers later).
        std::vector<std::string> shots = s.input(f, [&](int nw, int nh) { glfwSetWindowSize(window, nw, nh); });
        ImGui::NewFrame();
        int w = 0, h = 0;
        glfwGetWindowSize(window, &w, &h);
        s.app.frame(w, h, opt.sync);
        ImGui::Render();
        int fw = 0, fh = 0;
        glfwGetFramebufferSize(window, &fw, &fh);
        glViewport(0, 0, fw, fh);
        glClearColor(0.f, 0.f, 0.f, 1.f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        s.endFrame(f, shots, fw, fh);
        glfwSwapBuffers(window);
      }
      s.finish(f);
      gKeyApp = nullptr;
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  } catch (...) {
    gKeyApp = nullptr;
    if (ImGui::GetCurrentContext()) {
      if (ImGui::GetIO().BackendRendererUserData) ImGui_ImplOpenGL3_Shutdown();
      if (ImGui::GetIO().BackendPlatformUserData) ImGui_ImplGlfw_Shutdown();
      ImGui::DestroyContext();
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    throw;
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  std::printf("window: %d frame(s)\n", f);
  return 0;
}

bool haveDisplay() {
  const char* x = std::getenv("DISPLAY");
  const char* wl = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (wl && *wl);
}

}  // namespace

int runViewer(const ViewOptions& optIn) {
  if (optIn.headless) return runHeadless(optIn);
  if (!haveDisplay()) {
    ViewOptions opt = optIn;
    if (opt.screenshot.empty()) opt.screenshot = "tcvol-view.png";
    if (opt.frames == 0 && opt.events.empty()) opt.frames = 2;
    std::printf("tcvol view: no display (DISPLAY and WAYLAND_DISPLAY are not set): drawing headless with OSMesa to %s\n",
                opt.screenshot.c_str());
    return runHeadless(opt);
  }
  return runWindow(optIn);
}

}  // namespace tcvol
