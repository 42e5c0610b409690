#include "renderer/settings.h"

#include <cstring>
#include <string>
#include <type_traits>

#include "renderer/error.h"

namespace tcvol {

const char* renderModeName(RenderMode m) {
  switch (m) {
    case RenderMode::Fast: return "fast";
    case RenderMode::Brute: return "brute";
    case RenderMode::Reference: return "reference";
  }
  return "?";
}

RenderMode parseRenderMode(const char* name) {
  if (!std::strcmp(name, "fast")) return RenderMode::Fast;
  if (!std::strcmp(name, "brute")) return RenderMode::Brute;
  if (!std::strcmp(name, "reference")) return RenderMode::Reference;
  throw Error(std::string("unknown render mode '") + name + "' (expected fast, brute or reference)");
}

const char* stereoModeName(StereoMode m) {
  switch (m) {
    case StereoMode::Off: return "off";
    case StereoMode::Anaglyph: return "anaglyph";
    case StereoMode::SideBySide: return "side-by-side";
  }
  return "?";
}

StereoMode parseStereoMode(const char* name) {
  if (!std::strcmp(name, "off")) return StereoMode::Off;
  if (!std::strcmp(name, "anaglyph")) return StereoMode::Anaglyph;
  if (!std::strcmp(name, "side-by-side")) return StereoMode::SideBySide;
  throw Error(std::string("unknown stereo mode '") + name + "' (expected off, anaglyph or side-by-side)");
}

const char* scheduleName(Schedule s) {
  switch (s) {
    case Schedule::Balanced: return "balanced";
    case Schedule::Dynamic: return "dynamic";
    case Schedule::Stealing: return "stealing";
  }
  return "?";
}

Schedule parseSchedule(const char* name) {
  if (!std::strcmp(name, "balanced")) return Schedule::Balanced;
  if (!std::strcmp(name, "dynamic")) return Schedule::Dynamic;
  if (!std::strcmp(name, "stealing")) return Schedule::Stealing;
  throw Error(std::string("unknown schedule '") + name + "' (expected balanced, dynamic or stealing)");
}

const char* compositeName(Composite c) {
  switch (c) {
    case Composite::Over: return "over";
    case Composite::Mip: return "mip";
    case Composite::MinIp: return "minip";
  }
  return "?";
}

Composite parseComposite(const char* name) {
  if (!std::strcmp(name, "over")) return Composite::Over;
  if (!std::strcmp(name, "mip")) return Composite::Mip;
  if (!std::strcmp(name, "minip")) return Composite::MinIp;
  throw Error(std::string("unknown composite '") + name + "' (expected over, mip or minip)");
}

bool sameFields(const Settings& a, const Settings& b, unsigned roles) {
  bool same = true;
  forEachSettingsField(a, b, [&](const char*, const auto& x, const auto& y, unsigned r) {
    if (!(r & roles)) return;
    if constexpr (std::is_array_v<std::remove_cvref_t<decltype(x)>>) {
      for (std::size_t k = 0; k < std::extent_v<std::remove_cvref_t<decltype(x)>>; ++k) same = same && x[k] == y[k];
    } else {
      same = same && x == y;
    }
  });
  return same;
}

}  // namespace tcvol
