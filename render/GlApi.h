// SPDX-License-Identifier: GPL-3.0-or-later
// The GL 1.x entry points the renderer uses, as function pointers. Nothing is
// linked against libGL: each back end fills this table from its own
// get-proc-address (OSMesaGetProcAddress, eglGetProcAddress), which is what
// lets one painter path serve both and the binary start without Mesa.
#pragma once

#include <GL/gl.h>

#include <string>

namespace btsynth::render {

// Looks up one entry point by name; null when the library lacks it.
using GlProcLookup = void* (*)(const char* name, void* context);

struct GlApi {
  void (*Viewport)(GLint, GLint, GLsizei, GLsizei) = nullptr;
  void (*MatrixMode)(GLenum) = nullptr;
  void (*LoadIdentity)() = nullptr;
  void (*Ortho)(GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble) = nullptr;
  void (*ClearColor)(GLclampf, GLclampf, GLclampf, GLclampf) = nullptr;
  void (*ClearDepth)(GLclampd) = nullptr;
  void (*Clear)(GLbitfield) = nullptr;
  void (*Enable)(GLenum) = nullptr;
  void (*Disable)(GLenum) = nullptr;
  void (*BlendFunc)(GLenum, GLenum) = nullptr;
  void (*DepthFunc)(GLenum) = nullptr;
  void (*DepthMask)(GLboolean) = nullptr;
  void (*ShadeModel)(GLenum) = nullptr;
  void (*EnableClientState)(GLenum) = nullptr;
  void (*DisableClientState)(GLenum) = nullptr;
  void (*VertexPointer)(GLint, GLenum, GLsizei, const GLvoid*) = nullptr;
  void (*ColorPointer)(GLint, GLenum, GLsizei, const GLvoid*) = nullptr;
  void (*DrawArrays)(GLenum, GLint, GLsizei) = nullptr;
  void (*PixelStorei)(GLenum, GLint) = nullptr;
  void (*ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, GLvoid*) = nullptr;
  void (*Finish)() = nullptr;
  GLenum (*GetError)() = nullptr;
  const GLubyte* (*GetString)(GLenum) = nullptr;

  // Fills every pointer; returns "" or "missing GL entry point glFoo".
  std::string load(GlProcLookup lookup, void* context);
};

}  // namespace btsynth::render
