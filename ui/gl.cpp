#include "ui/gl.h"

#include <string>

#include "renderer/error.h"

#define TCVOL_GL_DEFINE(name) tcvol_##name##_t tcvol_##name = nullptr;
TCVOL_GL_FUNCTIONS(TCVOL_GL_DEFINE)
#undef TCVOL_GL_DEFINE

namespace tcvol::gl {

void load(void* (*getProc)(const char* name)) {
  // #name is taken before the macro gl... -> tcvol_gl... applies, so it is the real GL name.
#define TCVOL_GL_LOAD(name)                                                         \
  tcvol_##name = reinterpret_cast<tcvol_##name##_t>(getProc(#name));          \
  if (!tcvol_##name) throw Error(std::string("OpenGL entry point ") + #name + " not found");
  TCVOL_GL_FUNCTIONS(TCVOL_GL_LOAD)
#undef TCVOL_GL_LOAD
}

}  // namespace tcvol::gl
