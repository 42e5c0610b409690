#pragma once
// Keyboard shortcuts and mouse controls (also listed in docs/viewer.md).
namespace tcvol::ui {

struct Shortcut {
  const char* keys;
  const char* what;
};
extern const Shortcut kShortcuts[];
extern const int kShortcutCount;

void DrawHelpPanel();

}  // namespace tcvol::ui
