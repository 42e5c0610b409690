#pragma once
// The OpenGL 3.3 core entry points tcvol and the ImGui OpenGL3 backend use, as function
// pointers loaded at run time from the current context (GLFW's glXGetProcAddress or
// OSMesaGetProcAddress). Nothing links libGL or libOSMesa: the window path lets GLFW load
// libGL.so.1, the headless path dlopens libOSMesa.so.8, so one process only ever holds one
// of them (style.md, "Known trap"). The prototypes of glcorearb.h are declared but never
// referenced; every gl* name below is a macro for our pointer.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

namespace tcvol::gl {
// Loads every entry point through `getProc`; throws tcvol::Error naming the first missing one.
void load(void* (*getProc)(const char* name));
}  // namespace tcvol::gl

// X(name): one line per entry point.
#define TCVOL_GL_FUNCTIONS(X) \
  X(glActiveTexture) \
  X(glAttachShader) \
  X(glBindBuffer) \
  X(glBindSampler) \
  X(glBindTexture) \
  X(glBindVertexArray) \
  X(glBlendEquation) \
  X(glBlendEquationSeparate) \
  X(glBlendFuncSeparate) \
  X(glBufferData) \
  X(glBufferSubData) \
  X(glClear) \
  X(glClearColor) \
  X(glCompileShader) \
  X(glCreateProgram) \
  X(glCreateShader) \
  X(glDeleteBuffers) \
  X(glDeleteProgram) \
  X(glDeleteShader) \
  X(glDeleteTextures) \
  X(glDeleteVertexArrays) \
  X(glDetachShader) \
  X(glDisable) \
  X(glDrawElements) \
  X(glDrawElementsBaseVertex) \
  X(glEnable) \
  X(glEnableVertexAttribArray) \
  X(glFinish) \
  X(glGenBuffers) \
  X(glGenTextures) \
  X(glGenVertexArrays) \
  X(glGetAttribLocation) \
  X(glGetError) \
  X(glGetIntegerv) \
  X(glGetProgramInfoLog) \
  X(glGetProgramiv) \
  X(glGetShaderInfoLog) \
  X(glGetShaderiv) \
  X(glGetString) \
  X(glGetStringi) \
  X(glGetUniformLocation) \
  X(glIsEnabled) \
  X(glLinkProgram) \
  X(glPixelStorei) \
  X(glPolygonMode) \
  X(glReadBuffer) \
  X(glReadPixels) \
  X(glScissor) \
  X(glShaderSource) \
  X(glTexImage2D) \
  X(glTexParameteri) \
  X(glTexSubImage2D) \
  X(glUniform1i) \
  X(glUniformMatrix4fv) \
  X(glUseProgram) \
  X(glVertexAttribPointer) \
  X(glViewport)

// Declared before the macros below exist, so &::name is still glcorearb.h's prototype.
#define TCVOL_GL_DECLARE(name) \
  using tcvol_##name##_t = decltype(&::name); \
  extern tcvol_##name##_t tcvol_##name;
TCVOL_GL_FUNCTIONS(TCVOL_GL_DECLARE)
#undef TCVOL_GL_DECLARE

#define glActiveTexture tcvol_glActiveTexture
#define glAttachShader tcvol_glAttachShader
#define glBindBuffer tcvol_glBindBuffer
#define glBindSampler tcvol_glBindSampler
#define glBindTexture tcvol_glBindTexture
#define glBindVertexArray tcvol_glBindVertexArray
#define glBlendEquation tcvol_glBlendEquation
#define glBlendEquationSeparate tcvol_glBlendEquationSeparate
#define glBlendFuncSeparate tcvol_glBlendFuncSeparate
#define glBufferData tcvol_glBufferData
#define glBufferSubData tcvol_glBufferSubData
#define glClear tcvol_glClear
#define glClearColor tcvol_glClearColor
#define glCompileShader tcvol_glCompileShader
#define glCreateProgram tcvol_glCreateProgram
#define glCreateShader tcvol_glCreateShader
#define glDeleteBuffers tcvol_glDeleteBuffers
#define glDeleteProgram tcvol_glDeleteProgram
#define glDeleteShader tcvol_glDeleteShader
#define glDeleteTextures tcvol_glDeleteTextures
#define glDeleteVertexArrays tcvol_glDeleteVertexArrays
#define glDetachShader tcvol_glDetachShader
#define glDisable tcvol_glDisable
#define glDrawElements tcvol_glDrawElements
#define glDrawElementsBaseVertex tcvol_glDrawElementsBaseVertex
#define glEnable tcvol_glEnable
#define glEnableVertexAttribArray tcvol_glEnableVertexAttribArray
#define glFinish tcvol_glFinish
#define glGenBuffers tcvol_glGenBuffers
#define glGenTextures tcvol_glGenTextures
#define glGenVertexArrays tcvol_glGenVertexArrays
#define glGetAttribLocation tcvol_glGetAttribLocation
#define glGetError tcvol_glGetError
#define glGetIntegerv tcvol_glGetIntegerv
#define glGetProgramInfoLog tcvol_glGetProgramInfoLog
#define glGetProgramiv tcvol_glGetProgramiv
#define glGetShaderInfoLog tcvol_glGetShaderInfoLog
#define glGetShaderiv tcvol_glGetShaderiv
#define glGetString tcvol_glGetString
#define glGetStringi tcvol_glGetStringi
#define glGetUniformLocation tcvol_glGetUniformLocation
#define glIsEnabled tcvol_glIsEnabled
#define glLinkProgram tcvol_glLinkProgram
#define glPixelStorei tcvol_glPixelStorei
#define glPolygonMode tcvol_glPolygonMode
#define glReadBuffer tcvol_glReadBuffer
#define glReadPixels tcvol_glReadPixels
#define glScissor tcvol_glScissor
#define glShaderSource tcvol_glShaderSource
#define glTexImage2D tcvol_glTexImage2D
#define glTexParameteri tcvol_glTexParameteri
#define glTexSubImage2D tcvol_glTexSubImage2D
#define glUniform1i tcvol_glUniform1i
#define glUniformMatrix4fv tcvol_glUniformMatrix4fv
#define glUseProgram tcvol_glUseProgram
#define glVertexAttribPointer tcvol_glVertexAttribPointer
#define glViewport tcvol_glViewport
