#include "ui/view_texture.h"

#include <algorithm>
#include <cstdint>

#include <imgui.h>

#include "ui/gl.h"
#include "view/render_worker.h"

namespace tcvol::ui {

ViewTexture::~ViewTexture() {
  if (tex_) glDeleteTextures(1, &tex_);
}

void ViewTexture::upload(const RenderedFrame& f) {
  if (f.rgba8.empty()) return;
  GLint lastTex = 0, lastAlign = 0, lastRowLength = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &lastTex);
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &lastAlign);
  glGetIntegerv(GL_UNPACK_ROW_LENGTH, &lastRowLength);
  if (!tex_) glGenTextures(1, &tex_);
  glBindTexture(GL_TEXTURE_2D, tex_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  if (f.width != width_ || f.height != height_) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, f.width, f.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    width_ = f.width;
    height_ = f.height;
  }
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, f.width, f.height, GL_RGBA, GL_UNSIGNED_BYTE, f.rgba8.data());
  glPixelStorei(GL_UNPACK_ROW_LENGTH, lastRowLength);
  glPixelStorei(GL_UNPACK_ALIGNMENT, lastAlign);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(lastTex));
}

WidgetRect ViewTexture::draw(ImDrawList* list, const WidgetRect& r) const {
  if (empty()) return r;
  const float rw = r.x1 - r.x0, rh = r.y1 - r.y0;
  const float s = std::min(rw / width_, rh / height_);
  const float w = width_ * s, h = height_ * s;
  const float x0 = r.x0 + 0.5f * (rw - w), y0 = r.y0 + 0.5f * (rh - h);
  list->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(tex_)), ImVec2(x0, y0), ImVec2(x0 + w, y0 + h));
  return {x0, y0, x0 + w, y0 + h};
}

}  // namespace tcvol::ui
