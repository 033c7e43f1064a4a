#include "render/gl_programs.h"

#include <string>

#include <fmt/format.h>

namespace polywall::render {

namespace {

// Every program maps image pixels (y down) to clip space with y down too, so the framebuffer's row 0
// is the image's top row and glReadPixels needs no flip.
constexpr const char* kDiscVertex = R"(#version 330 core
layout(location = 0) in vec2 corner;  // quad corner in [-1, 1]^2
layout(location = 1) in vec2 centre;  // per instance, pixels
uniform vec2 image_size;
uniform float radius_px;
out vec2 offset_px;
void main() {
  offset_px = corner * (radius_px + 1.0);
  vec2 p = centre + offset_px;
  gl_Position = vec4(2.0 * p / image_size - 1.0, 0.0, 1.0);
}
)";

constexpr const char* kDiscFragment = R"(#version 330 core
in vec2 offset_px;
uniform float radius_px;
uniform float outline_px;
uniform vec4 fill;
uniform vec4 outline;
out vec4 colour;
void main() {
  float d = length(offset_px);
  // Coverage falls from 1 to 0 across the last pixel: the edge is anti-aliased, the centre exact.
  float cover = clamp(radius_px + 0.5 - d, 0.0, 1.0);
  if (cover <= 0.0) discard;
  float inner = outline_px > 0.0 ? clamp(radius_px - outline_px + 0.5 - d, 0.0, 1.0) : 1.0;
  vec4 c = mix(outline, fill, inner);
  colour = vec4(c.rgb, c.a * cover);
}
)";

constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec2 position;  // pixels
void main() { gl_Position = vec4(position, 0.0, 1.0); }
)";

constexpr const char* kLineGeometry = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 image_size;
uniform float width_px;
out float across_px;
void emit(vec2 p, float across) {
  across_px = across;
  gl_Position = vec4(2.0 * p / image_size - 1.0, 0.0, 1.0);
  EmitVertex();
}
void main() {
  vec2 a = gl_in[0].gl_Position.xy, b = gl_in[1].gl_Position.xy;
  vec2 d = b - a;
  float len = length(d);
  vec2 t = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 n = vec2(-t.y, t.x);
  float h = 0.5 * width_px + 1.0;
  // Square caps half a width long close the gaps at the joints of a polyline.
  a -= t * (0.5 * width_px);
  b += t * (0.5 * width_px);
  emit(a + n * h, h);
  emit(a - n * h, -h);
  emit(b + n * h, h);
  emit(b - n * h, -h);
  EndPrimitive();
}
)";

constexpr const char* kLineFragment = R"(#version 330 core
in float across_px;
uniform float width_px;
uniform vec4 fill;
out vec4 colour;
void main() {
  float cover = clamp(0.5 * width_px + 0.5 - abs(across_px), 0.0, 1.0);
  if (cover <= 0.0) discard;
  colour = vec4(fill.rgb, fill.a * cover);
}
)";

constexpr const char* kFlatVertex = kLineVertex;

constexpr const char* kFlatVertexMapped = R"(#version 330 core
layout(location = 0) in vec2 position;  // pixels
uniform vec2 image_size;
void main() { gl_Position = vec4(2.0 * position / image_size - 1.0, 0.0, 1.0); }
)";

constexpr const char* kFlatFragment = R"(#version 330 core
uniform vec4 fill;
out vec4 colour;
void main() { colour = fill; }
)";

GLuint compile(const GlApi& gl, GLenum type, const char* source, const char* name) {
  GLuint s = gl.CreateShader(type);
  gl.ShaderSource(s, 1, &source, nullptr);
  gl.CompileShader(s);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = "";
    gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
    gl.DeleteShader(s);
    throw RenderError(fmt::format("GL shader '{}' does not compile: {}", name, log));
  }
  return s;
}

GLuint link(const GlApi& gl, const char* name, const char* vs, const char* gs, const char* fs) {
  GLuint p = gl.CreateProgram();
  GLuint shaders[3] = {compile(gl, GL_VERTEX_SHADER, vs, name),
                       gs ? compile(gl, GL_GEOMETRY_SHADER, gs, name) : 0,
                       compile(gl, GL_FRAGMENT_SHADER, fs, name)};
  for (GLuint s : shaders)
    if (s) gl.AttachShader(p, s);
  gl.LinkProgram(p);
  for (GLuint s : shaders)
    if (s) gl.DeleteShader(s);
  GLint ok = 0;
  gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = "";
    gl.GetProgramInfoLog(p, sizeof log, nullptr, log);
    gl.DeleteProgram(p);
    throw RenderError(fmt::format("GL program '{}' does not link: {}", name, log));
  }
  return p;
}

}  // namespace

GlPrograms compile_programs(const GlApi& gl) {
  GlPrograms p;
  p.disc = link(gl, "disc", kDiscVertex, nullptr, kDiscFragment);
  p.line = link(gl, "line", kFlatVertex, kLineGeometry, kLineFragment);
  p.flat = link(gl, "flat", kFlatVertexMapped, nullptr, kFlatFragment);
  return p;
}

void delete_programs(const GlApi& gl, const GlPrograms& p) {
  gl.DeleteProgram(p.disc);
  gl.DeleteProgram(p.line);
  gl.DeleteProgram(p.flat);
}

}  // namespace polywall::render
