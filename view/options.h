#pragma once
// Command-line options shared by render, view and bench: the scene (volume, TF, window) and
// every field of Settings, registered once so the subcommands agree on names and defaults.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/volume_io.h"
#include "renderer/settings.h"

namespace tcvol {

struct SceneOptions {
  std::string volume = "builtin:efield";
  std::string tf;  // empty: the dataset's preset or grey-ramp
  std::string dims, type, spacing, endian = "little", window;
  // No --window: the data's own range [min, max] instead of the type's (u8: 0-255), so the TF
  // spans the values the file holds. The viewer's default; render and bench keep the type range.
  bool dataWindow = false;
  // A placement with left-handed directions: the volume mirrored along i into a right-handed
  // one (view/orientation.h), so that turning the camera can show the anatomy unmirrored.
  bool rightHanded = false;
  RawOptions raw() const;
};

void addSceneOptions(CLI::App& app, SceneOptions& scene, bool volumeRequired);
constexpr int kMaxThreads = 256;  // --threads: more only costs memory (per-thread buffers)
// Registers --size, --azimuth ... --threads and the acceleration flags. `sizeText` receives
// --size WxH, applied by applySettingsText(), which also checks every number (finite, in range).
void addSettingsOptions(CLI::App& app, Settings& s, std::string& sizeText, std::string& modeText);
void applySettingsText(Settings& s, const std::string& sizeText, const std::string& modeText);

// --crop X0:X1,Y0:Y1,Z0:Z1 (fractions of the volume's extent) and --clip-plane NX,NY,NZ,D
// (repeatable, up to 6; world units) into s.clip (renderer/clip_region.h); the texts are
// checked by applyClipText, which throws Error with one line naming the flag.
struct ClipText {
  std::string crop;
  std::vector<std::string> planes;
};
void addClipOptions(CLI::App& app, ClipText& text);
void applyClipText(Settings& s, const ClipText& text);

// The default TF for a volume spec: its preset if one has the dataset's name, else grey-ramp.
std::string defaultTransferFunction(const std::string& volumeSpec);

}  // namespace tcvol
