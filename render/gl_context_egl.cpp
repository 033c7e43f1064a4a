// EGL on Mesa's surfaceless platform: no window system, no DISPLAY; OSMesa's successor.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <mutex>

#include <fmt/format.h>

#include "render/gl_context.h"

namespace polywall::render {

namespace {

std::string egl_error(const char* what) { return fmt::format("EGL: {} (error 0x{:x})", what, eglGetError()); }

// EGL gives a process one display per platform, and eglInitialize and eglTerminate do not count its users:
// the first context initialises it and the last one terminates it, so that destroying one renderer leaves
// the others working.
std::mutex display_mutex;
int display_users = 0;

class EglContext final : public GlContext {
 public:
  EglContext() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!client || !std::strstr(client, "EGL_MESA_platform_surfaceless"))
      throw RenderError("EGL: the surfaceless platform (EGL_MESA_platform_surfaceless) is not available");
    auto get_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_display) throw RenderError("EGL: eglGetPlatformDisplayEXT is missing");
    {
      const std::lock_guard lock(display_mutex);
      const EGLDisplay display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr))
        throw RenderError(egl_error("cannot open the surfaceless display"));
      display_ = display;
      ++display_users;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) fail("desktop OpenGL is not supported");
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                     EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display_, config_attribs, &config, 1, &count) || count < 1) fail("no OpenGL config");
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) fail("refused a GL 3.3 core context");
    make_current();
  }
  ~EglContext() override { release(); }

  GlProc proc(const char* name) const override { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); }

  void bind() override {
    // EGL skips binding a context it believes current, so release it first: OSMesa may have taken over
    // the shared dispatch meanwhile. Surfaceless: no default framebuffer, we draw into our own.
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw RenderError(egl_error("cannot make the context current"));
  }

 private:
  [[noreturn]] void fail(const char* what) {
    std::string msg = egl_error(what);
    release();
    throw RenderError(msg);
  }
  void release() {
    if (display_ == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    const std::lock_guard lock(display_mutex);
    if (--display_users == 0) eglTerminate(display_);
    display_ = EGL_NO_DISPLAY;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> make_egl_context() { return std::make_unique<EglContext>(); }

}  // namespace polywall::render
