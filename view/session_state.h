#pragma once
// A viewer session as the state file keeps it (docs/viewer.md, "State file"): `tcvol view
// --state FILE` writes it, under the key "session", when the viewer ends; `tcvol view
// --restore FILE` starts the viewer from it. Everything in it comes from outside: the reader
// checks every value (types, finite numbers, ranges) and fails with one line naming the key.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/settings.h"
#include "renderer/transfer_function.h"
#include "view/tracker.h"

namespace tcvol {

struct SessionState {
  std::string volume = "builtin:efield";  // a file or builtin:NAME
  Settings settings;                      // settings.camera: the base camera (the mouse's)
  TrackerPose pose;                       // the tracker's pose on top of it
  std::vector<TfPoint> tf;                // the TF shown
  double renderScale = 1;                 // render size / view size
  bool timeCritical = true;               // off: the fixed level settings.level
  int windowWidth = 1024, windowHeight = 640;

  bool operator==(const SessionState& o) const;
};

// The largest state file read (a session is a few KB; the frame log beside it up to ~1 MB).
constexpr std::size_t kMaxStateFileBytes = 16u << 20;

// The "session" object of a state file.
nlohmann::json sessionJson(const SessionState& s);
// From a state file's text (its "session" object); `source` names it in messages. Throws Error.
SessionState parseSessionState(const std::string& text, const std::string& source);
// Reads a state file (a regular file of at most kMaxStateFileBytes). Throws Error.
SessionState loadSessionState(const std::string& path);

}  // namespace tcvol
