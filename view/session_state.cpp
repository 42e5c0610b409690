#include "view/session_state.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string_view>
#include <type_traits>

#include "io/settings_json.h"
#include "renderer/error.h"
#include "renderer/input_file.h"
#include "view/options.h"

namespace tcvol {

namespace {

constexpr int kStateVersion = 1;

// A state file's value under `key`, checked; messages say "SOURCE: session.KEY: ...".
class Reader {
 public:
  Reader(const nlohmann::json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) fail("", "must be an object");
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(where_ + (key.empty() ? "" : "." + key) + ": " + what);
  }
  bool has(const std::string& key) const { return j_.contains(key); }
  const nlohmann::json& at(const std::string& key) {
    seen_.insert(key);
    auto it = j_.find(key);
    if (it == j_.end()) fail(key, "missing");
    return *it;
  }
  double number(const std::string& key, double lo, double hi) {
    const nlohmann::json& v = at(key);
    if (!v.is_number()) fail(key, "must be a number");
    const double d = v.get<double>();
    if (!(d >= lo && d <= hi)) fail(key, "must lie in [" + shortNumber(lo) + ", " + shortNumber(hi) + "], got " + shortNumber(d));
    return d;
  }
  int integer(const std::string& key, int lo, int hi) {
    const double d = number(key, lo, hi);
    if (d != std::floor(d)) fail(key, "must be an integer, got " + shortNumber(d));
    return static_cast<int>(d);
  }
  bool boolean(const std::string& key) {
    const nlohmann::json& v = at(key);
    if (!v.is_boolean()) fail(key, "must be true or false");
    return v.get<bool>();
  }
  std::string text(const std::string& key) {
    const nlohmann::json& v = at(key);
    if (!v.is_string()) fail(key, "must be a string");
    return v.get<std::string>();
  }
  // Keys the reader did not ask for: a typo or a file from elsewhere.
  void noOthers() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!seen_.count(it.key())) fail(escapeForMessage(it.key()), "unknown key");
  }
  const std::string& where() const { return where_; }

 private:
  const nlohmann::json& j_;
  std::string where_;
  std::set<std::string> seen_;
};

// The settings as stored (not as rendered: settingsJson() writes the effective step and
// thread count), so that a session reads back equal.
nlohmann::json storedSettings(const Settings& s) {
  nlohmann::json j = nlohmann::json::object();
  forEachSettingsField(s, [&](const char* name, const auto& v, unsigned) {
    using T = std::remove_cvref_t<decltype(v)>;
    if constexpr (std::is_same_v<T, RenderMode>) j[name] = renderModeName(v);
    else if constexpr (std::is_same_v<T, Schedule>) j[name] = scheduleName(v);
    else if constexpr (std::is_same_v<T, StereoMode>) j[name] = stereoModeName(v);
    else if constexpr (std::is_same_v<T, Composite>) j[name] = compositeName(v);
    else if constexpr (std::is_same_v<T, ClipRegion>) j[name] = clipRegionJson(v);
    else if constexpr (std::is_array_v<T>) j[name] = std::vector<double>(std::begin(v), std::end(v));
    else j[name] = v;
  });
  return j;
}

Settings readSettings(const nlohmann::json& j, const std::string& where) {
  Reader r(j, where);
  Settings s;
  forEachSettingsField(s, [&](const char* name, auto& v, unsigned) {
    using T = std::remove_cvref_t<decltype(v)>;
    if constexpr (std::is_same_v<T, bool>) {
      // A state file from before pre-integration: post-classified (the default).
      if (std::string_view(name) == "preintegrate" && !r.has(name)) return;
      v = r.boolean(name);
    }
    else if constexpr (std::is_same_v<T, int>) v = r.integer(name, 0, 1000000);
    else if constexpr (std::is_same_v<T, double>) v = r.number(name, -1e300, 1e300);  // finite; ranges below
    else if constexpr (std::is_same_v<T, ClipRegion>) {
      if (!r.has(name)) return;  // a state file from before clipping: nothing clipped
      try {
        v = parseClipRegionJson(r.at(name));
      } catch (const Error& e) {
        r.fail(name, e.what());
      }
    }
    else if constexpr (std::is_array_v<T>) {
      const nlohmann::json& a = r.at(name);
      if (!a.is_array() || a.size() != std::size(v)) r.fail(name, "must be an array of " + std::to_string(std::size(v)) + " numbers");
      for (std::size_t i = 0; i < std::size(v); ++i) {
        if (!a[i].is_number() || !(a[i].get<double>() >= 0 && a[i].get<double>() <= 1))
          r.fail(name, "must hold numbers in [0, 1]");
        v[i] = static_cast<float>(a[i].get<double>());
      }
    } else {
      if (std::is_same_v<T, Composite> && !r.has(name)) return;  // a state file from before MIP: over
      const std::string t = r.text(name);
      try {
        if constexpr (std::is_same_v<T, RenderMode>) v = parseRenderMode(t.c_str());
        else if constexpr (std::is_same_v<T, Schedule>) v = parseSchedule(t.c_str());
        else if constexpr (std::is_same_v<T, Composite>) v = parseComposite(t.c_str());
        else v = parseStereoMode(t.c_str());
      } catch (const Error& e) {
        r.fail(name, e.what());
      }
    }
  });
  r.noOthers();
  if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384) r.fail("width", "width and height must lie in [1, 16384]");
  if (s.imageRegion < 1 || s.imageRegion > 64) r.fail("image_region", "must lie in [1, 64]");
  if (s.level > 64) r.fail("level", "must lie in [0, 64]");
  try {
    applySettingsText(s, "", "");  // the command line's checks (camera, zoom, step, ert, budget ...)
  } catch (const Error& e) {
    r.fail("", e.what());
  }
  return s;
}

}  // namespace

bool SessionState::operator==(const SessionState& o) const {
  auto same = [](const TfPoint& a, const TfPoint& b) { return a.v == b.v && a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a; };
  if (tf.size() != o.tf.size()) return false;
  for (std::size_t i = 0; i < tf.size(); ++i)
    if (!same(tf[i], o.tf[i])) return false;
  return volume == o.volume && settings == o.settings && pose.x == o.pose.x && pose.y == o.pose.y && pose.z == o.pose.z &&
         pose.yaw == o.pose.yaw && pose.pitch == o.pose.pitch && pose.roll == o.pose.roll && renderScale == o.renderScale &&
         timeCritical == o.timeCritical && windowWidth == o.windowWidth && windowHeight == o.windowHeight;
}

nlohmann::json sessionJson(const SessionState& s) {
  nlohmann::json tf = nlohmann::json::array();
  for (const TfPoint& p : s.tf) tf.push_back({p.v, p.r, p.g, p.b, p.a});
  return {{"version", kStateVersion},
          {"volume", s.volume},
          {"settings", storedSettings(s.settings)},
          {"tracker", {{"x", s.pose.x}, {"y", s.pose.y}, {"z", s.pose.z}, {"yaw", s.pose.yaw}, {"pitch", s.pose.pitch}, {"roll", s.pose.roll}}},
          {"tf", tf},
          {"render_scale", s.renderScale},
          {"time_critical", s.timeCritical},
          {"window", {s.windowWidth, s.windowHeight}}};
}

SessionState parseSessionState(const std::string& text, const std::string& source) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // The library's message says where ("at line 3, column 7") and what; its text is ours to quote.
    throw Error(source + ": not a state file (JSON: " + escapeForMessage(e.what(), 160) + ")");
  }
  if (!doc.is_object() || !doc.contains("session"))
    throw Error(source + ": not a state file of tcvol view (no \"session\"; written by `tcvol view --state`)");
  Reader r(doc["session"], source + ": session");
  const int version = r.integer("version", 0, 1000000);
  if (version != kStateVersion)
    r.fail("version", "is " + std::to_string(version) + ", this tcvol reads version " + std::to_string(kStateVersion));
  SessionState s;
  s.volume = r.text("volume");
  if (s.volume.empty() || s.volume.size() > 4096) r.fail("volume", "must be a file name or builtin:NAME of 1 to 4096 bytes");
  for (char c : s.volume)
    if (static_cast<unsigned char>(c) < 0x20) r.fail("volume", "holds a control byte: '" + escapeForMessage(s.volume) + "'");
  s.settings = readSettings(r.at("settings"), r.where() + ".settings");
  {
    Reader t(r.at("tracker"), r.where() + ".tracker");
    s.pose.x = t.number("x", -1, 1);
    s.pose.y = t.number("y", -1, 1);
    s.pose.z = t.number("z", -1, 1);
    s.pose.yaw = t.number("yaw", -kMaxCameraValue, kMaxCameraValue);
    s.pose.pitch = t.number("pitch", -kMaxCameraValue, kMaxCameraValue);
    s.pose.roll = t.number("roll", -kMaxCameraValue, kMaxCameraValue);
    t.noOthers();
  }
  {
    const nlohmann::json& tf = r.at("tf");
    if (!tf.is_array() || tf.size() < 1 || tf.size() > 4096) r.fail("tf", "must be an array of 1 to 4096 points");
    for (const auto& p : tf) {
      if (!p.is_array() || p.size() != 5) r.fail("tf", "every point must be [v, r, g, b, a]");
      double x[5];
      for (int i = 0; i < 5; ++i) {
        if (!p[i].is_number() || !(p[i].get<double>() >= 0 && p[i].get<double>() <= 1))
          r.fail("tf", "every value must be a number in [0, 1]");
        x[i] = p[i].get<double>();
      }
      s.tf.push_back({x[0], x[1], x[2], x[3], x[4]});
    }
    try {
      TransferFunction check(s.tf);  // v non-decreasing
    } catch (const Error& e) {
      r.fail("tf", e.what());
    }
  }
  s.renderScale = r.number("render_scale", 0.05, 1);
  s.timeCritical = r.boolean("time_critical");
  {
    const nlohmann::json& w = r.at("window");
    if (!w.is_array() || w.size() != 2 || !w[0].is_number() || !w[1].is_number())
      r.fail("window", "must be [width, height]");
    const double ww = w[0].get<double>(), wh = w[1].get<double>();
    if (!(ww >= 64 && ww <= 16384 && wh >= 64 && wh <= 16384) || ww != std::floor(ww) || wh != std::floor(wh))
      r.fail("window", "width and height must be integers in [64, 16384]");
    s.windowWidth = static_cast<int>(ww);
    s.windowHeight = static_cast<int>(wh);
  }
  r.noOthers();
  return s;
}

SessionState loadSessionState(const std::string& path) {
  requireRegularFile(path, "state file");
  std::ifstream in(path, std::ios::binary);
  std::string text;
  text.resize(kMaxStateFileBytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw Error("cannot read state file '" + escapeForMessage(path) + "'");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxStateFileBytes)
    throw Error("state file '" + escapeForMessage(path) + "' is larger than " + std::to_string(kMaxStateFileBytes >> 20) + " MiB");
  return parseSessionState(text, "state file '" + escapeForMessage(path) + "'");
}

}  // namespace tcvol
