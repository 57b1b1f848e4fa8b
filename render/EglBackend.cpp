// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/EglBackend.h"

#include "render/LoadError.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstring>
#include <string_view>

namespace btsynth::render {
namespace {

std::string eglErrorName(EGLint code) {
  switch (code) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "EGL error 0x%04X", static_cast<unsigned>(code));
      return buf;
    }
  }
}

// Extension strings are space-separated names; match whole names only.
bool hasExtension(const char* list, std::string_view name) {
  if (!list) return false;
  std::string_view all(list);
  for (std::size_t pos = 0; (pos = all.find(name, pos)) != std::string_view::npos;
       pos += name.size()) {
    bool startOk = pos == 0 || all[pos - 1] == ' ';
    bool endOk = pos + name.size() == all.size() || all[pos + name.size()] == ' ';
    if (startOk && endOk) return true;
  }
  return false;
}

class EglBackend final : public GlBackend {
 public:
  ~EglBackend() override;
  const char* name() const override { return "egl"; }
  std::string bind(int width, int height) override;
  void unbind() override { makeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }
  const GlApi& gl() const override { return gl_; }
  const std::string& renderer() const override { return renderer_; }

  std::string open(const std::string& library);

 private:
  static void* lookup(const char* name, void* self) {
    return reinterpret_cast<void*>(static_cast<EglBackend*>(self)->getProcAddress_(name));
  }
  std::string failure(const char* what) const {
    return std::string(what) + " failed: " + eglErrorName(getError_());
  }

  void* handle_ = nullptr;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  bool initialized_ = false;

  __eglMustCastToProperFunctionPointerType (*getProcAddress_)(const char*) = nullptr;
  const char* (*queryString_)(EGLDisplay, EGLint) = nullptr;
  EGLint (*getError_)() = nullptr;
  EGLBoolean (*initialize_)(EGLDisplay, EGLint*, EGLint*) = nullptr;
  EGLBoolean (*terminate_)(EGLDisplay) = nullptr;
  EGLBoolean (*bindApi_)(EGLenum) = nullptr;
  EGLBoolean (*chooseConfig_)(EGLDisplay, const EGLint*, EGLConfig*, EGLint, EGLint*) = nullptr;
  EGLContext (*createContext_)(EGLDisplay, EGLConfig, EGLContext, const EGLint*) = nullptr;
  EGLBoolean (*destroyContext_)(EGLDisplay, EGLContext) = nullptr;
  EGLBoolean (*makeCurrent_)(EGLDisplay, EGLSurface, EGLSurface, EGLContext) = nullptr;

  // Framebuffer objects (GL 3.0 / ARB_framebuffer_object): the surfaceless
  // platform has no default framebuffer to draw into.
  void (*genFramebuffers_)(GLsizei, GLuint*) = nullptr;
  void (*bindFramebuffer_)(GLenum, GLuint) = nullptr;
  void (*genRenderbuffers_)(GLsizei, GLuint*) = nullptr;
  void (*deleteRenderbuffers_)(GLsizei, const GLuint*) = nullptr;
  void (*bindRenderbuffer_)(GLenum, GLuint) = nullptr;
  void (*renderbufferStorage_)(GLenum, GLenum, GLsizei, GLsizei) = nullptr;
  void (*framebufferRenderbuffer_)(GLenum, GLenum, GLenum, GLuint) = nullptr;
  GLenum (*checkFramebufferStatus_)(GLenum) = nullptr;

  GLuint framebuffer_ = 0, colour_ = 0, depth_ = 0;
  int fbWidth_ = 0, fbHeight_ = 0;
  GlApi gl_;
  std::string renderer_;
};

EglBackend::~EglBackend() {
  if (context_ != EGL_NO_CONTEXT) {
    makeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    destroyContext_(display_, context_);  // takes the framebuffer with it
  }
  if (initialized_) terminate_(display_);
}

std::string EglBackend::open(const std::string& library) {
  handle_ = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) return loadError(library);
  // Never dlclose()d, as with OSMesa: Mesa does not survive unloading.
  auto sym = [this](auto& slot, const char* name) {
    slot = reinterpret_cast<std::remove_reference_t<decltype(slot)>>(dlsym(handle_, name));
    return slot != nullptr;
  };
  bool all = sym(getProcAddress_, "eglGetProcAddress") & sym(queryString_, "eglQueryString") &
             sym(getError_, "eglGetError") & sym(initialize_, "eglInitialize") &
             sym(terminate_, "eglTerminate") & sym(bindApi_, "eglBindAPI") &
             sym(chooseConfig_, "eglChooseConfig") & sym(createContext_, "eglCreateContext") &
             sym(destroyContext_, "eglDestroyContext") & sym(makeCurrent_, "eglMakeCurrent");
  if (!all) return library + " lacks the EGL 1.4 entry points";

  if (!hasExtension(queryString_(EGL_NO_DISPLAY, EGL_EXTENSIONS), "EGL_MESA_platform_surfaceless"))
    return "EGL lacks EGL_MESA_platform_surfaceless";
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      getProcAddress_("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay) return "EGL lacks eglGetPlatformDisplayEXT";
  display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display_ == EGL_NO_DISPLAY) return failure("eglGetPlatformDisplayEXT(surfaceless)");
  EGLint major = 0, minor = 0;
  if (!initialize_(display_, &major, &minor)) return failure("eglInitialize");
  initialized_ = true;

  const char* ext = queryString_(display_, EGL_EXTENSIONS);
  if (!hasExtension(ext, "EGL_KHR_surfaceless_context"))
    return "EGL display lacks EGL_KHR_surfaceless_context";
  if (!bindApi_(EGL_OPENGL_API)) return failure("eglBindAPI(EGL_OPENGL_API)");
  // With no surface the config matters only for compatibility; prefer none.
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!hasExtension(ext, "EGL_KHR_no_config_context")) {
    const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_DONT_CARE, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                              EGL_NONE};
    EGLint count = 0;
    if (!chooseConfig_(display_, attribs, &config, 1, &count) || count < 1)
      return "EGL has no config for desktop OpenGL";
  }
  // No version requested: a compatibility profile, which fixed-function needs.
  const EGLint contextAttribs[] = {EGL_NONE};
  context_ = createContext_(display_, config, EGL_NO_CONTEXT, contextAttribs);
  if (context_ == EGL_NO_CONTEXT) return failure("eglCreateContext");
  if (!makeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    return failure("eglMakeCurrent");

  std::string error = gl_.load(lookup, this);
  auto gl = [this, &error](auto& slot, const char* name) {
    slot = reinterpret_cast<std::remove_reference_t<decltype(slot)>>(getProcAddress_(name));
    if (!slot && error.empty()) error = std::string("missing GL entry point ") + name;
  };
  gl(genFramebuffers_, "glGenFramebuffers");
  gl(bindFramebuffer_, "glBindFramebuffer");
  gl(genRenderbuffers_, "glGenRenderbuffers");
  gl(deleteRenderbuffers_, "glDeleteRenderbuffers");
  gl(bindRenderbuffer_, "glBindRenderbuffer");
  gl(renderbufferStorage_, "glRenderbufferStorage");
  gl(framebufferRenderbuffer_, "glFramebufferRenderbuffer");
  gl(checkFramebufferStatus_, "glCheckFramebufferStatus");
  if (error.empty()) {
    const GLubyte* r = gl_.GetString(GL_RENDERER);
    renderer_ = r ? reinterpret_cast<const char*>(r) : "unknown";
    genFramebuffers_(1, &framebuffer_);
  }
  unbind();
  return error;
}

std::string EglBackend::bind(int width, int height) {
  if (!makeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    return failure("eglMakeCurrent");
  bindFramebuffer_(GL_FRAMEBUFFER, framebuffer_);
  if (width != fbWidth_ || height != fbHeight_) {
    if (colour_) {
      GLuint old[] = {colour_, depth_};
      deleteRenderbuffers_(2, old);
    }
    GLuint rb[2] = {};
    genRenderbuffers_(2, rb);
    colour_ = rb[0];
    depth_ = rb[1];
    bindRenderbuffer_(GL_RENDERBUFFER, colour_);
    renderbufferStorage_(GL_RENDERBUFFER, GL_RGBA8, width, height);
    framebufferRenderbuffer_(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    bindRenderbuffer_(GL_RENDERBUFFER, depth_);
    renderbufferStorage_(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    framebufferRenderbuffer_(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    bindRenderbuffer_(GL_RENDERBUFFER, 0);
    fbWidth_ = width;
    fbHeight_ = height;
  }
  GLenum status = checkFramebufferStatus_(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "framebuffer %dx%d incomplete (status 0x%04X)", width, height,
                  static_cast<unsigned>(status));
    fbWidth_ = fbHeight_ = 0;  // rebuild next time
    return buf;
  }
  return "";
}

}  // namespace

BackendOpenResult openEglBackend(const std::string& library) { return openBackend<EglBackend>(library); }

}  // namespace btsynth::render
