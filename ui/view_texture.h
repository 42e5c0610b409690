#pragma once
// The finished frame as an OpenGL texture: reallocated when its size changes, otherwise
// updated in place with glTexSubImage2D; the GL state it touches is restored.
#include <cstdint>

#include "ui/widget_rects.h"

struct ImDrawList;

namespace tcvol::ui {

struct RenderedFrame;

class ViewTexture {
 public:
  ViewTexture() = default;
  ~ViewTexture();
  ViewTexture(const ViewTexture&) = delete;
  ViewTexture& operator=(const ViewTexture&) = delete;

  void upload(const RenderedFrame& frame);
  bool empty() const { return tex_ == 0 || width_ == 0; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Draws the texture centred in `r`, scaled to fit with its aspect kept; returns where.
  WidgetRect draw(ImDrawList* list, const WidgetRect& r) const;

 private:
  unsigned tex_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace tcvol::ui
