// OSMesa: Mesa's software context, default on Debian 12 (removed from Mesa in 25.1, see EGL).
#include <GL/osmesa.h>

#include <fmt/format.h>

#include "render/gl_context.h"

namespace polywall::render {

namespace {

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw RenderError("OSMesa refused a GL 3.3 core context (is libosmesa6 installed?)");
    make_current();
  }
  ~OsmesaContext() override { OSMesaDestroyContext(ctx_); }

  GlProc proc(const char* name) const override {
    return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
  }

  void bind() override {
    // OSMesa insists on a colour buffer; we draw into our own framebuffer object, so one pixel will do.
    if (!OSMesaMakeCurrent(ctx_, pixel_, GL_UNSIGNED_BYTE, 1, 1))
      throw RenderError("OSMesa could not make its context current");
  }

 private:
  OSMesaContext ctx_ = nullptr;
  unsigned char pixel_[4] = {};
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace polywall::render
