#include "render/gl_painter.h"

#include <fmt/format.h>

#include "render/gl_programs.h"

namespace polywall::render {

namespace {

void set_colour(const GlApi& gl, GLuint program, const char* name, Rgba c) {
  gl.Uniform4f(gl.GetUniformLocation(program, name), c.r / 255.f, c.g / 255.f, c.b / 255.f, c.a / 255.f);
}

}  // namespace

struct GlPainter::Impl {
  const GlApi& gl;
  GlPrograms programs;
  GLuint fbo = 0, colour_rb = 0, stencil_rb = 0;
  GLuint vao = 0, quad_vbo = 0, instance_vbo = 0, vertex_vbo = 0;
  int width = 0, height = 0;

  explicit Impl(const GlApi& api) : gl(api) {
    programs = compile_programs(gl);
    gl.GenFramebuffers(1, &fbo);
    gl.GenRenderbuffers(1, &colour_rb);
    gl.GenRenderbuffers(1, &stencil_rb);
    gl.GenVertexArrays(1, &vao);
    gl.GenBuffers(1, &quad_vbo);
    gl.GenBuffers(1, &instance_vbo);
    gl.GenBuffers(1, &vertex_vbo);
    gl.BindVertexArray(vao);
    const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    gl.BindBuffer(GL_ARRAY_BUFFER, quad_vbo);
    gl.BufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    gl.Enable(GL_BLEND);
    // Colour blends over; alpha accumulates to stay opaque over an opaque background.
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  }

  ~Impl() {
    gl.DeleteBuffers(1, &quad_vbo);
    gl.DeleteBuffers(1, &instance_vbo);
    gl.DeleteBuffers(1, &vertex_vbo);
    gl.DeleteVertexArrays(1, &vao);
    gl.DeleteRenderbuffers(1, &colour_rb);
    gl.DeleteRenderbuffers(1, &stencil_rb);
    gl.DeleteFramebuffers(1, &fbo);
    delete_programs(gl, programs);
  }

  void resize(int w, int h) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.BindRenderbuffer(GL_RENDERBUFFER, colour_rb);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    gl.BindRenderbuffer(GL_RENDERBUFFER, stencil_rb);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, stencil_rb);
    GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError(fmt::format("GL framebuffer of {}x{} is incomplete (0x{:x})", w, h, status));
    width = w;
    height = h;
  }

  void upload(GLuint vbo, const std::vector<float>& data) {
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
    // Orphaning: a fresh store each time, so the driver never waits on the previous draw.
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
                  GL_STREAM_DRAW);
  }

  // Attribute 0 = x, y pairs from `vbo`, one per vertex.
  void bind_vertices(GLuint vbo) {
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribDivisor(0, 0);
  }
};

GlPainter::GlPainter(const GlApi& gl) : impl_(std::make_unique<Impl>(gl)) {}
GlPainter::~GlPainter() = default;

void GlPainter::begin(int width, int height, Rgba background) {
  auto& m = *impl_;
  // fill_polygon leaves the stencil all zero, so it is cleared only when new: one full-screen clear
  // less per frame.
  GLbitfield clear = GL_COLOR_BUFFER_BIT;
  if (width != m.width || height != m.height) {
    m.resize(width, height);
    clear |= GL_STENCIL_BUFFER_BIT;
  }
  m.gl.BindFramebuffer(GL_FRAMEBUFFER, m.fbo);
  m.gl.Viewport(0, 0, width, height);
  m.gl.Disable(GL_SCISSOR_TEST);
  m.gl.ClearColor(background.r / 255.f, background.g / 255.f, background.b / 255.f, 1.f);
  m.gl.Clear(clear);
}

void GlPainter::clip(const PixelRect& r) {
  auto& m = *impl_;
  m.gl.Enable(GL_SCISSOR_TEST);
  // Pixel rows run top-down in our framebuffer too, so the rectangle needs no flip.
  m.gl.Scissor(r.left, r.top, r.width, r.height);
}

void GlPainter::discs(const std::vector<float>& centres, float radius_px, Rgba fill, Rgba outline,
                      float outline_px) {
  auto& m = *impl_;
  if (centres.empty()) return;
  const GLuint p = m.programs.disc;
  m.gl.UseProgram(p);
  m.gl.Uniform2f(m.gl.GetUniformLocation(p, "image_size"), float(m.width), float(m.height));
  m.gl.Uniform1f(m.gl.GetUniformLocation(p, "radius_px"), radius_px);
  m.gl.Uniform1f(m.gl.GetUniformLocation(p, "outline_px"), outline_px);
  set_colour(m.gl, p, "fill", fill);
  set_colour(m.gl, p, "outline", outline);
  m.bind_vertices(m.quad_vbo);
  m.upload(m.instance_vbo, centres);
  m.gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  m.gl.EnableVertexAttribArray(1);
  m.gl.VertexAttribDivisor(1, 1);
  m.gl.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(centres.size() / 2));
  m.gl.VertexAttribDivisor(1, 0);
  m.gl.DisableVertexAttribArray(1);
}

void GlPainter::polylines(const std::vector<float>& vertices, const std::vector<int>& firsts,
                          const std::vector<int>& counts, float width_px, Rgba colour, bool closed) {
  auto& m = *impl_;
  if (vertices.empty() || firsts.empty()) return;
  const GLuint p = m.programs.line;
  m.gl.UseProgram(p);
  m.gl.Uniform2f(m.gl.GetUniformLocation(p, "image_size"), float(m.width), float(m.height));
  m.gl.Uniform1f(m.gl.GetUniformLocation(p, "width_px"), width_px);
  set_colour(m.gl, p, "fill", colour);
  m.upload(m.vertex_vbo, vertices);
  m.bind_vertices(m.vertex_vbo);
  m.gl.MultiDrawArrays(closed ? GL_LINE_LOOP : GL_LINE_STRIP, firsts.data(), counts.data(),
                       static_cast<GLsizei>(firsts.size()));
}

void GlPainter::fill_polygon(const std::vector<float>& vertices, Rgba fill) {
  auto& m = *impl_;
  if (vertices.size() < 6) return;
  const GLuint p = m.programs.flat;
  const auto n = static_cast<GLsizei>(vertices.size() / 2);
  m.gl.UseProgram(p);
  m.gl.Uniform2f(m.gl.GetUniformLocation(p, "image_size"), float(m.width), float(m.height));
  set_colour(m.gl, p, "fill", fill);
  m.upload(m.vertex_vbo, vertices);
  m.bind_vertices(m.vertex_vbo);
  // Even-odd fill by stencil: a fan from vertex 0 flips each pixel once per triangle covering it, so
  // pixels inside the polygon end odd, whatever its shape; then paint where odd and reset to zero.
  m.gl.Enable(GL_STENCIL_TEST);
  m.gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  m.gl.StencilFunc(GL_ALWAYS, 0, 0xff);
  m.gl.StencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  m.gl.DrawArrays(GL_TRIANGLE_FAN, 0, n);
  m.gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  m.gl.StencilFunc(GL_NOTEQUAL, 0, 0xff);
  m.gl.StencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
  m.gl.DrawArrays(GL_TRIANGLE_FAN, 0, n);
  m.gl.Disable(GL_STENCIL_TEST);
}

void GlPainter::read_bgra(std::uint8_t* out) {
  auto& m = *impl_;
  m.gl.BindFramebuffer(GL_FRAMEBUFFER, m.fbo);
  m.gl.ReadPixels(0, 0, m.width, m.height, GL_BGRA, GL_UNSIGNED_BYTE, out);
  GLenum err = m.gl.GetError();
  if (err != GL_NO_ERROR) throw RenderError(fmt::format("GL error 0x{:x} while drawing", err));
}

}  // namespace polywall::render
