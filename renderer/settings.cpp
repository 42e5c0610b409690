#include "renderer/settings.h"

#include <cstring>
#include <string>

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

const char* scheduleName(Schedule s) { return s == Schedule::Balanced ? "balanced" : "dynamic"; }

Schedule parseSchedule(const char* name) {
  if (!std::strcmp(name, "balanced")) return Schedule::Balanced;
  if (!std::strcmp(name, "dynamic")) return Schedule::Dynamic;
  throw Error(std::string("unknown schedule '") + name + "' (expected balanced or dynamic)");
}

}  // namespace tcvol
