// OSMesa (llvmpipe) back end of the renderer: executes a Frame's batches with
// the fixed-function pipeline of a GL 4.5 compatibility context, using
// client-side vertex arrays. One context per call; nothing global.
//
// Anti-aliasing: the frame is drawn into a multisampled FBO and resolved with
// glBlitFramebuffer into the OSMesa buffer. llvmpipe rasterizes tile by tile,
// each tile by one thread in submission order, so the result does not depend
// on LP_NUM_THREADS (checked: byte-identical PNGs with 1 and 2 threads), and
// we do not touch the environment.

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "render_internal.hpp"

namespace oto::sim::render_detail {
namespace {

class Context {
 public:
  explicit Context(const std::string& what) {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (ctx_ == nullptr) throw std::runtime_error(what + ": cannot create OSMesa context");
  }
  ~Context() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  OSMesaContext get() const { return ctx_; }

 private:
  OSMesaContext ctx_ = nullptr;
};

// Multisampled colour + depth/stencil FBO, deleted on scope exit.
class MsaaTarget {
 public:
  MsaaTarget(int width, int height, int samples) {
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(2, rb_);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width,
                                     height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              rb_[1]);
    complete_ = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  }
  ~MsaaTarget() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(2, rb_);
  }
  MsaaTarget(const MsaaTarget&) = delete;
  MsaaTarget& operator=(const MsaaTarget&) = delete;
  bool complete() const { return complete_; }
  GLuint fbo() const { return fbo_; }

 private:
  GLuint fbo_ = 0;
  GLuint rb_[2] = {0, 0};
  bool complete_ = false;
};

GLenum gl_mode(Primitive p) {
  switch (p) {
    case Primitive::kTriangles: return GL_TRIANGLES;
    case Primitive::kLines: return GL_LINES;
    case Primitive::kPoints: return GL_POINTS;
  }
  return GL_TRIANGLES;
}

void draw_batches(const Frame& frame) {
  const float w = static_cast<float>(frame.width), h = static_cast<float>(frame.height);
  glViewport(0, 0, frame.width, frame.height);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_MULTISAMPLE);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glClearColor(frame.clear.r / 255.0f, frame.clear.g / 255.0f, frame.clear.b / 255.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);

  // Pixel space: x right, y down, z = NDC depth (glOrtho with near 1, far -1
  // maps eye z straight to NDC z).
  const float pixel_proj[16] = {2 / w, 0, 0, 0, 0, -2 / h, 0, 0, 0, 0, 1, 0, -1, 1, 0, 1};
  for (const Batch& b : frame.batches) {
    if (b.num_vertices() == 0) continue;
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(b.space == Space::kWorld ? frame.projection.data() : pixel_proj);
    glMatrixMode(GL_MODELVIEW);
    if (b.space == Space::kWorld)
      glLoadMatrixf(frame.view.data());
    else
      glLoadIdentity();
    switch (b.stencil) {
      case Stencil::kNone:
        glDisable(GL_STENCIL_TEST);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthFunc(GL_LEQUAL);
        if (b.depth_test) glEnable(GL_DEPTH_TEST); else glDisable(GL_DEPTH_TEST);
        glDepthMask(b.depth_write ? GL_TRUE : GL_FALSE);
        break;
      case Stencil::kWinding:
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 0, 0xFF);
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glDepthFunc(GL_LEQUAL);
        if (b.depth_test) glEnable(GL_DEPTH_TEST); else glDisable(GL_DEPTH_TEST);
        glDepthMask(GL_FALSE);
        break;
      case Stencil::kCover:
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_NOTEQUAL, 0, 0xFF);
        glStencilOp(GL_KEEP, GL_ZERO, GL_ZERO);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthFunc(GL_ALWAYS);
        if (b.depth_write) glEnable(GL_DEPTH_TEST); else glDisable(GL_DEPTH_TEST);
        glDepthMask(b.depth_write ? GL_TRUE : GL_FALSE);
        break;
    }
    if (b.blend) glEnable(GL_BLEND); else glDisable(GL_BLEND);
    if (b.primitive == Primitive::kLines) glLineWidth(std::max(1.0f, b.size_px));
    if (b.primitive == Primitive::kPoints) glPointSize(std::max(1.0f, b.size_px));
    glVertexPointer(3, GL_FLOAT, 0, b.xyz.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, b.rgba.data());
    glDrawArrays(gl_mode(b.primitive), 0, static_cast<GLsizei>(b.num_vertices()));
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisable(GL_STENCIL_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
}

}  // namespace

std::vector<uint8_t> rasterize(const Frame& frame, const std::string& what) {
  if (frame.width <= 0 || frame.height <= 0)
    throw std::runtime_error(what + ": invalid image size");
  Context context(what);
  GLint max_w = 0, max_h = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
  if (frame.width > max_w || frame.height > max_h)
    throw std::runtime_error(what + ": image " + std::to_string(frame.width) + "x" +
                             std::to_string(frame.height) + " exceeds OSMesa limit " +
                             std::to_string(max_w) + "x" + std::to_string(max_h));
  const size_t n = static_cast<size_t>(frame.width) * static_cast<size_t>(frame.height);
  std::vector<uint8_t> buffer(4 * n, 0);
  if (!OSMesaMakeCurrent(context.get(), buffer.data(), GL_UNSIGNED_BYTE, frame.width,
                         frame.height))
    throw std::runtime_error(what + ": cannot bind OSMesa buffer");
  while (glGetError() != GL_NO_ERROR) {
  }

  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int samples = std::min(frame.msaa_samples, static_cast<int>(max_samples));
  if (samples > 1) {
    MsaaTarget target(frame.width, frame.height, samples);
    if (!target.complete()) throw std::runtime_error(what + ": multisample framebuffer incomplete");
    draw_batches(frame);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target.fbo());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, frame.width, frame.height, 0, 0, frame.width, frame.height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  } else {
    draw_batches(frame);
  }
  glFinish();
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR)
    throw std::runtime_error(what + ": GL error 0x" + [&] {
      char s[16];
      std::snprintf(s, sizeof s, "%04x", static_cast<unsigned>(err));
      return std::string(s);
    }());

  // OSMesa row 0 is the bottom: flip to row 0 at the top, force opaque.
  std::vector<uint8_t> out(4 * n);
  const size_t row = 4 * static_cast<size_t>(frame.width);
  for (int y = 0; y < frame.height; ++y)
    std::memcpy(out.data() + row * static_cast<size_t>(y),
                buffer.data() + row * static_cast<size_t>(frame.height - 1 - y), row);
  for (size_t i = 0; i < n; ++i) out[4 * i + 3] = 255;
  return out;
}

}  // namespace oto::sim::render_detail
