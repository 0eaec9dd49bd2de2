// OSMesa (llvmpipe) offscreen rasterisation of a Canvas. GL entry points come straight from
// libOSMesa's exported symbols (GL_GLEXT_PROTOTYPES); libGL/libOpenGL must not be linked next to
// it, or the glvnd dispatcher takes the calls and they fail silently (docs/dependencies.md).

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <mutex>
#include <stdexcept>
#include <string>

#include "canvas.hpp"
#include "text.hpp"

namespace vleader::render::detail {
namespace {

constexpr int kSamples = 4;

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec4 col;
uniform vec2 size;
out vec4 vcol;
void main() {
  gl_Position = vec4(pos.x / size.x * 2.0 - 1.0, 1.0 - pos.y / size.y * 2.0, pos.z, 1.0);
  vcol = col;
})";

const char* kFragmentShader = R"(#version 330 core
in vec4 vcol;
out vec4 color;
void main() { color = vcol; })";

GLuint compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("render: shader compilation failed: ") + log);
  }
  return s;
}

// One context for the process: creating one costs ~70 ms, so figures reuse it. Rendering is
// serialised by the mutex; the context is made current on the calling thread each time.
class GlContext {
 public:
  static GlContext& instance() {
    static GlContext* ctx = new GlContext();  // never destroyed: Mesa's own exit handlers run last
    return *ctx;
  }
  std::mutex mutex;

  void makeCurrent() {
    if (!OSMesaMakeCurrent(ctx_, dummy_, GL_UNSIGNED_BYTE, 16, 16))
      throw std::runtime_error("render: OSMesaMakeCurrent failed");
    if (!program_) init();
  }

  void ensureTargets(int w, int h) {
    if (w == fbo_w_ && h == fbo_h_) return;
    if (fbo_ms_) {
      glDeleteFramebuffers(1, &fbo_ms_);
      glDeleteFramebuffers(1, &fbo_resolve_);
      glDeleteRenderbuffers(1, &rb_color_ms_);
      glDeleteRenderbuffers(1, &rb_depth_ms_);
      glDeleteRenderbuffers(1, &rb_color_);
    }
    glGenRenderbuffers(1, &rb_color_ms_);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_color_ms_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_RGBA8, w, h);
    glGenRenderbuffers(1, &rb_depth_ms_);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_depth_ms_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_DEPTH_COMPONENT24, w, h);
    glGenFramebuffers(1, &fbo_ms_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_ms_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb_color_ms_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb_depth_ms_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("render: multisample framebuffer incomplete");
    glGenRenderbuffers(1, &rb_color_);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glGenFramebuffers(1, &fbo_resolve_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_resolve_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb_color_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("render: resolve framebuffer incomplete");
    fbo_w_ = w;
    fbo_h_ = h;
  }

  GLuint program() const { return program_; }
  GLuint vao() const { return vao_; }
  GLuint vbo() const { return vbo_; }
  GLuint fboMs() const { return fbo_ms_; }
  GLuint fboResolve() const { return fbo_resolve_; }
  GLint sizeUniform() const { return size_uniform_; }

 private:
  GlContext() {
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
    if (!ctx_) throw std::runtime_error("render: OSMesaCreateContextAttribs (core 3.3) failed");
  }

  void init() {
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program_ = glCreateProgram();
    glAttachShader(program_, vs);
    glAttachShader(program_, fs);
    glLinkProgram(program_);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("render: shader link failed");
    glDeleteShader(vs);
    glDeleteShader(fs);
    size_uniform_ = glGetUniformLocation(program_, "size");
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenBuffers(1, &vbo_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(0));
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
  }

  OSMesaContext ctx_ = nullptr;
  unsigned char dummy_[16 * 16 * 4] = {};
  GLuint program_ = 0, vao_ = 0, vbo_ = 0;
  GLint size_uniform_ = -1;
  GLuint fbo_ms_ = 0, fbo_resolve_ = 0, rb_color_ms_ = 0, rb_depth_ms_ = 0, rb_color_ = 0;
  int fbo_w_ = 0, fbo_h_ = 0;
};

// Every batch (region < 0) or only those of one raster region.
Image drawBatches(const Canvas& canvas, int region) {
  const int w = canvas.width(), h = canvas.height();
  if (w <= 0 || h <= 0 || w > 8192 || h > 8192)
    throw std::runtime_error("render: figure size " + std::to_string(w) + "x" + std::to_string(h) +
                             " out of range (1..8192)");
  Image image(w, h);
  {
    auto& gl = GlContext::instance();
    std::lock_guard<std::mutex> lock(gl.mutex);
    gl.makeCurrent();
    gl.ensureTargets(w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, gl.fboMs());
    glViewport(0, 0, w, h);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(1, 1, 1, 1);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_MULTISAMPLE);
    glDepthFunc(GL_LEQUAL);
    glUseProgram(gl.program());
    glUniform2f(gl.sizeUniform(), float(w), float(h));
    glBindVertexArray(gl.vao());
    glBindBuffer(GL_ARRAY_BUFFER, gl.vbo());
    for (const auto& b : canvas.batches()) {
      if (b.vertices.empty() || (region >= 0 && b.region != region)) continue;
      switch (b.depth) {
        case DepthMode::None:
          glDisable(GL_DEPTH_TEST);
          glDepthMask(GL_FALSE);
          break;
        case DepthMode::Opaque:
          glEnable(GL_DEPTH_TEST);
          glDepthMask(GL_TRUE);
          break;
        case DepthMode::Translucent:
          glEnable(GL_DEPTH_TEST);
          glDepthMask(GL_FALSE);
          break;
      }
      if (b.scissor) {
        glEnable(GL_SCISSOR_TEST);
        const auto& s = *b.scissor;
        glScissor(s[0], h - (s[1] + s[3]), s[2], s[3]);  // GL's origin is bottom left
      } else {
        glDisable(GL_SCISSOR_TEST);
      }
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(b.vertices.size() * sizeof(Vertex)), b.vertices.data(),
                   GL_STREAM_DRAW);
      glDrawArrays(GL_TRIANGLES, 0, GLsizei(b.vertices.size()));
    }
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl.fboMs());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl.fboResolve());
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl.fboResolve());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    std::vector<std::uint8_t> rows(std::size_t(w) * h * 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR) throw std::runtime_error("render: OpenGL error " + std::to_string(err));
    glFinish();
    // GL rows are bottom-up.
    for (int y = 0; y < h; ++y)
      std::copy_n(&rows[std::size_t(h - 1 - y) * w * 4], std::size_t(w) * 4, image.pixel(0, y));
  }
  for (auto* p = image.rgba.data(); p != image.rgba.data() + image.rgba.size(); p += 4) p[3] = 255;
  return image;
}

}  // namespace

Image rasterize(const Canvas& canvas) {
  Image image = drawBatches(canvas, -1);
  for (const auto& t : canvas.texts()) drawText(image, t);
  return image;
}

Image rasterizeRegion(const Canvas& canvas, int region) { return drawBatches(canvas, region); }

}  // namespace vleader::render::detail
