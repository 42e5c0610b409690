// The viewer under hostile input and outputs (README.md, "Reliability"): extreme wheels keep
// the pose finite, NaN input stops at the events file's boundary, the promised outputs are
// written all or none, and a scripted quit still writes the screenshot.
#ifdef TCVOL_HAVE_UI
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_util.h"

namespace tcvol {
namespace {

namespace fs = std::filesystem;

struct ViewResult {
  int rc = -1;  // -1: a signal
  std::string out;
};

fs::path dir() {
  const fs::path d = test::outputDir() / "viewer-hostile";
  fs::create_directories(d);
  return d;
}

ViewResult view(const std::string& name, const std::string& events, const std::string& args) {
  const fs::path ev = dir() / (name + ".events");
  std::ofstream(ev) << events;
  const std::string cmd = "'" + std::string(TCVOL_BINARY) + "' view --headless -v builtin:spheres --size 320x240 --events '" +
                          ev.string() + "' " + args + " 2>&1";
  ViewResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

TEST(ViewerHostile, ExtremeWheelsKeepThePoseAndZoomFinite) {
  const fs::path state = dir() / "wheels.json";
  const ViewResult r = view("wheels",
                            "2 click @tab.budget 0.5 0.5\n6 wheel 0 -100\n7 wheel 0 100\n8 click @tab.tracker 0.5 0.5\n"
                            "12 move @tracker.pad 0.5 0.5\n13 wheel 100\n14 wheel -100\n15 move @view 0.5 0.5\n16 wheel 100\n"
                            "17 wheel -100\n",
                            "--state " + q(state));
  ASSERT_EQ(r.rc, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(state));
  for (auto& [k, v] : j["tracker"].items()) EXPECT_TRUE(std::isfinite(v.get<double>())) << k;
  for (auto& [k, v] : j["camera"].items()) EXPECT_TRUE(std::isfinite(v.get<double>())) << k;
}

TEST(ViewerHostile, NanOrHugeWheelsStopAtTheEventsFile) {
  for (const char* ev : {"2 move @tracker.pad 0.5 0.5\n3 wheel nan\n", "2 move @view 0.5 0.5\n3 wheel nan\n",
                         "2 click @tab.budget 0.5 0.5\n6 wheel 0 -1e8\n"}) {
    const ViewResult r = view("nan-wheel", ev, "");
    EXPECT_EQ(r.rc, 1) << ev << r.out;
    EXPECT_NE(r.out.find("wheel"), std::string::npos) << r.out;
  }
}

TEST(ViewerHostile, AScriptedQuitStillWritesTheScreenshot) {
  const fs::path shot = dir() / "quit.png";
  fs::remove(shot);
  const ViewResult r = view("quit", "3 quit\n", "--screenshot " + q(shot));
  ASSERT_EQ(r.rc, 0) << r.out;
  const Image img = readPng(shot.string());
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 240);
}

TEST(ViewerHostile, OutputsAreAllOrNone) {
  const fs::path d = dir() / "all-or-none";
  fs::remove_all(d);
  fs::create_directories(d / "a-folder");
  const std::string shot = " --screenshot " + q(d / "shot.png");
  const ViewResult s = view("state-dir", "3 quit\n", shot + " --state " + q(d / "a-folder"));
  EXPECT_EQ(s.rc, 1) << s.out;
  EXPECT_NE(s.out.find("is a directory"), std::string::npos) << s.out;
  const ViewResult rec = view("record-missing", "3 quit\n", shot + " --record " + q(d / "missing" / "x.path"));
  EXPECT_EQ(rec.rc, 1) << rec.out;
  EXPECT_NE(rec.out.find("does not exist"), std::string::npos) << rec.out;
  EXPECT_FALSE(fs::exists(d / "shot.png"));
  EXPECT_EQ(std::distance(fs::directory_iterator(d), {}), 1);  // only a-folder: no temporaries
  const ViewResult ok = view("all-ok", "3 quit\n", shot + " --state " + q(d / "s.json") + " --record " + q(d / "r.path"));
  ASSERT_EQ(ok.rc, 0) << ok.out;
  EXPECT_TRUE(fs::exists(d / "shot.png") && fs::exists(d / "s.json") && fs::exists(d / "r.path"));
}

// Under an address-space limit the viewer either runs or says why and exits 1; it never
// dies of a signal (ImGui used a failed malloc unchecked: SIGSEGV at ulimit -v 600000).
TEST(ViewerHostile, ShortMemoryIsAnErrorNotACrash) {
#if defined(TCVOL_SANITIZED)
  GTEST_SKIP() << "ASan reserves more address space than ulimit -v leaves";
#endif
  for (int kb : {300000, 450000, 600000, 750000, 900000}) {
    const std::string cmd = "ulimit -v " + std::to_string(kb) + "; '" + std::string(TCVOL_BINARY) +
                            "' view --headless -v builtin:spheres --size 320x240 --frames 3 --screenshot '" +
                            (dir() / "short-memory.png").string() + "' 2>&1";
    std::string out;
    FILE* p = ::popen(cmd.c_str(), "r");
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    const int st = ::pclose(p);
    ASSERT_TRUE(WIFEXITED(st)) << kb << " KB: " << out;
    const int rc = WEXITSTATUS(st);
    EXPECT_TRUE(rc == 0 || (rc == 1 && out.find("error") != std::string::npos) ||
                (rc == 1 && out.find("Thread creation failed") != std::string::npos))
        << kb << " KB: exit " << rc << ": " << out;
  }
}

}  // namespace
}  // namespace tcvol
#endif
