// OSMesa (llvmpipe) OpenGL context for offscreen rendering without a display.
#ifndef KUBIR_RENDER_GL_CONTEXT_H_
#define KUBIR_RENDER_GL_CONTEXT_H_

#include <vector>

namespace kubir::render {

// Owns an OSMesa RGBA context (24-bit depth, 8-bit stencil) and the client
// buffer it is bound to. MuJoCo renders into its own offscreen framebuffer;
// the client buffer only has to exist. Not copyable; one thread at a time.
class GlContext {
 public:
  // Creates the context and makes it current on a width x height buffer.
  // Sets LP_NUM_THREADS (>= 2) if unset. Throws kubir::Error on failure or
  // when the size exceeds the implementation's framebuffer limit.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current in the calling thread (cheap if it already is).
  void MakeCurrent();

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void* ctx_ = nullptr;  // OSMesaContext, kept opaque to keep GL out of here
  int width_;
  int height_;
  std::vector<unsigned char> buffer_;  // RGBA client buffer
};

}  // namespace kubir::render

#endif  // KUBIR_RENDER_GL_CONTEXT_H_
