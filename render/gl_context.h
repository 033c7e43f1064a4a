// The one thing that differs between backends: making a current GL 3.3 core context with no window.
// Everything else (framebuffer object, drawing, readback) is shared, through the loaded GlApi.
#pragma once

#include <memory>

#include "render/render.h"

namespace polywall::render {

using GlProc = void (*)();

class GlContext {
 public:
  virtual ~GlContext();
  // A GL entry point (core or extension) of this context's driver, or nullptr.
  virtual GlProc proc(const char* name) const = 0;
  // Makes the context current on the calling thread, at no cost when it already is; throws RenderError.
  void make_current();

 protected:
  // Binds the context for real. OSMesa and EGL share Mesa's GL dispatch, so either may have displaced
  // the other even where its own API still reports its context current.
  virtual void bind() = 0;
};

// Throw RenderError with what the driver said.
std::unique_ptr<GlContext> make_osmesa_context();
std::unique_ptr<GlContext> make_egl_context();
std::unique_ptr<GlContext> make_gl_context(Backend backend);

}  // namespace polywall::render
