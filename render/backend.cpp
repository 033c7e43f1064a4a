#include "render/gl_context.h"

namespace polywall::render {

namespace {
// The context this thread last bound, whichever backend it came from.
thread_local const GlContext* current_context = nullptr;
}  // namespace

// Tearing down any context may unbind Mesa's shared dispatch, so whichever comes next binds afresh.
GlContext::~GlContext() { current_context = nullptr; }

void GlContext::make_current() {
  if (current_context == this) return;
  current_context = nullptr;  // unknown until bind() succeeds
  bind();
  current_context = this;
}

const char* backend_name(Backend b) { return b == Backend::egl ? "egl" : "osmesa"; }

std::optional<Backend> parse_backend(const std::string& s) {
  if (s == "osmesa") return Backend::osmesa;
  if (s == "egl") return Backend::egl;
  return std::nullopt;
}

std::unique_ptr<GlContext> make_gl_context(Backend backend) {
  return backend == Backend::egl ? make_egl_context() : make_osmesa_context();
}

}  // namespace polywall::render
