// The viewer's state file (view/session_state.h): what --state writes, --restore reads back
// equal; every malformed value is a one-line Error naming its key.
#include "view/session_state.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "renderer/error.h"
#include "tests/test_util.h"

namespace tcvol {
namespace {

SessionState unusual() {
  SessionState s;
  s.volume = "/data/some head.nii.gz";
  s.settings.camera = {37.5, -12.25, 3, 1.75, -20, 7.5};
  s.settings.shading = true;
  s.settings.background[1] = 0.25f;
  s.settings.mode = RenderMode::Brute;
  s.settings.step = 0.3;
  s.settings.ert = 0.95;
  s.settings.threads = 3;
  s.settings.adaptiveDepth = false;
  s.settings.imageRegion = 3;
  s.settings.schedule = Schedule::Balanced;
  s.settings.level = 2;
  s.settings.budgetMs = 47.5;
  s.settings.lodScale = 0.7;
  s.settings.stereo = StereoMode::Anaglyph;
  s.settings.eyeSeparation = 6;
  s.settings.composite = Composite::MinIp;
  s.settings.clip.lo = {0.1, 0, 0.25};
  s.settings.clip.hi = {1, 0.7, 0.9};
  s.settings.clip.planeCount = 2;
  s.settings.clip.planes[0] = {glm::dvec3(0.6, 0, -0.8), 3.5};
  s.settings.clip.planes[1] = {glm::dvec3(0.1, 0.7, 0.1) / std::sqrt(0.51), -1.25};  // a normal that is not a round number
  s.pose = {0.1, -0.2, 0.3, 10, -20, 30};
  s.tf = {{0, 0, 0, 0, 0}, {0.3, 0.1, 0.2, 0.3, 0.1}, {0.3, 0.9, 0.8, 0.7, 0.6}, {1, 1, 1, 1, 1}};
  s.renderScale = 0.5;
  s.timeCritical = false;
  s.windowWidth = 800;
  s.windowHeight = 600;
  return s;
}

std::string stateText(const SessionState& s) {
  nlohmann::json j;
  j["frames"] = 3;  // a state file holds more than the session: the reader takes "session"
  j["session"] = sessionJson(s);
  return j.dump(2);
}

TEST(SessionState, RoundTripIsEqual) {
  const SessionState s = unusual();
  const SessionState back = parseSessionState(stateText(s), "t");
  EXPECT_TRUE(back == s);
  EXPECT_EQ(back.settings.camera.zoom, 1.75);
  EXPECT_EQ(back.tf.size(), 4u);
  EXPECT_FALSE(back == SessionState{});
  // Through a file too.
  const std::filesystem::path p = test::outputDir() / "session-roundtrip.json";
  std::ofstream(p) << stateText(s);
  EXPECT_TRUE(loadSessionState(p.string()) == s);
}

// Replaces the value at a JSON pointer of a good state file and expects a refusal whose
// message names `key`.
void expectRefused(const std::string& pointer, const nlohmann::json& value, const std::string& key) {
  nlohmann::json j = nlohmann::json::parse(stateText(unusual()));
  if (value.is_discarded()) j["session"].erase(nlohmann::json::json_pointer(pointer).back());
  else j[nlohmann::json::json_pointer("/session" + pointer)] = value;
  try {
    parseSessionState(j.dump(), "t");
    ADD_FAILURE() << "accepted " << pointer << " = " << value.dump();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(key), std::string::npos) << pointer << ": " << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(SessionState, AbsurdValuesNameTheirKey) {
  expectRefused("/settings/zoom", 0, "zoom");
  expectRefused("/settings/zoom", 1e9, "zoom");
  expectRefused("/settings/azimuth", 1e300, "camera");
  expectRefused("/settings/width", -1, "width");
  expectRefused("/settings/width", 1.5, "width");
  expectRefused("/settings/threads", 1e300, "threads");
  expectRefused("/settings/threads", 100000, "threads");
  expectRefused("/settings/level", 1000, "level");
  expectRefused("/settings/image_region", 0, "image_region");
  expectRefused("/settings/budget_ms", -5, "budget");
  expectRefused("/settings/ert", 0, "ert");
  expectRefused("/settings/step", 1e6, "step");
  expectRefused("/settings/background", {0, 2, 0}, "background");
  expectRefused("/settings/background", {0, 0}, "background");
  expectRefused("/settings/mode", "fastest", "mode");
  expectRefused("/settings/shading", 1, "shading");
  expectRefused("/settings/zoom", "1", "zoom");
  expectRefused("/settings/typo", 1, "typo");
  expectRefused("/settings/composite", "max", "composite");
  expectRefused("/settings/clip", 5, "clip");
  expectRefused("/settings/clip/lo", {0.5, 0.8, 0}, "clip");  // lo.y above hi.y
  expectRefused("/settings/clip/hi", {1, 0.7, 0.1}, "clip");   // hi.z below lo.z
  expectRefused("/settings/clip/lo", {0, -0.1, 0}, "clip");
  expectRefused("/settings/clip/hi", {1, 2, 1}, "clip");
  expectRefused("/settings/clip/planes", {{0, 0, 0, 1}}, "clip");
  expectRefused("/settings/clip/planes", {{1, 0, 0}}, "clip");
  expectRefused("/settings/clip/planes", nlohmann::json::array({{1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}}), "clip");
  expectRefused("/settings/clip/more", 1, "clip");
  expectRefused("/tracker/x", 5, "tracker.x");
  expectRefused("/tracker/yaw", 1e7, "tracker.yaw");
  expectRefused("/tf", nlohmann::json::array(), "tf");
  expectRefused("/tf/1/0", 2, "tf");
  expectRefused("/tf/1", {0.9, 0, 0, 0, 0}, "tf");  // v decreasing
  expectRefused("/tf/1", {0.3, 0, 0}, "tf");
  expectRefused("/render_scale", 0, "render_scale");
  expectRefused("/time_critical", "yes", "time_critical");
  expectRefused("/window", {10, 10}, "window");
  expectRefused("/window", 5, "window");
  expectRefused("/volume", "", "volume");
  expectRefused("/volume", std::string("a\x1b[2Jb"), "volume");
  expectRefused("/volume", 7, "volume");
  expectRefused("/version", 2, "version");
  expectRefused("/extra", true, "extra");
  expectRefused("/settings", nlohmann::json::value_t::discarded, "settings");  // missing
}

// A state file written before clipping existed has no "clip": nothing is clipped.
TEST(SessionState, AFileWithoutAClipRegionClipsNothing) {
  nlohmann::json j = nlohmann::json::parse(stateText(unusual()));
  j["session"]["settings"].erase("clip");
  const SessionState back = parseSessionState(j.dump(), "t");
  EXPECT_TRUE(back.settings.clip.clipsNothing());
}

// A state file written before pre-integration existed has no "preintegrate": off.
TEST(SessionState, AFileWithoutPreintegrateIsPostClassified) {
  SessionState st = unusual();
  st.settings.preintegrate = true;
  nlohmann::json j = nlohmann::json::parse(stateText(st));
  EXPECT_TRUE(parseSessionState(j.dump(), "t").settings.preintegrate);
  j["session"]["settings"].erase("preintegrate");
  EXPECT_FALSE(parseSessionState(j.dump(), "t").settings.preintegrate);
}

TEST(SessionState, NotAStateFileSaysSo) {
  for (const char* text : {"", "{", "[]", "{\"frames\": 3}", "{\"session\": 5}", "{\"session\": {\"version\": NaN}}",
                           "{\"session\": {\"version\": 1e999}}", "\x01\x02"}) {
    try {
      parseSessionState(text, "t");
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("t", 0), 0u) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
      for (char c : m) EXPECT_GE(static_cast<unsigned char>(c), 0x20) << m;
    }
  }
  EXPECT_THROW(loadSessionState("/dev/null"), Error);
  EXPECT_THROW(loadSessionState((test::outputDir() / "no-such-state.json").string()), Error);
}

}  // namespace
}  // namespace tcvol
