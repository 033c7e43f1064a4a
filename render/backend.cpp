#include "render/gl_context.h"

namespace polywall::render {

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
