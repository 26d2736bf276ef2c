#include "render/gl_context.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <thread>

#include "sim/mujoco_handles.h"

namespace kubir::render {

namespace {

// llvmpipe rasterises in LP_NUM_THREADS threads, read once when the first
// context is created; keep at least 2 so rendering is not single-threaded.
void SetLlvmpipeThreads() {
  if (std::getenv("LP_NUM_THREADS") != nullptr) return;
  unsigned n = std::max(2u, std::thread::hardware_concurrency());
  setenv("LP_NUM_THREADS", std::to_string(n).c_str(), 0);
}

}  // namespace

GlContext::GlContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw Error("render: resolution " + std::to_string(width) + "x" +
                std::to_string(height) + " is not positive");
  }
  SetLlvmpipeThreads();
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (!ctx) {
    throw Error(
        "render: cannot create an OSMesa context (OSMesaCreateContextExt "
        "failed; is libosmesa6 with llvmpipe installed?)");
  }
  ctx_ = ctx;
  buffer_.resize(static_cast<size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width,
                         height)) {
    OSMesaDestroyContext(ctx);
    ctx_ = nullptr;
    throw Error("render: OSMesaMakeCurrent failed for a " +
                std::to_string(width) + "x" + std::to_string(height) +
                " buffer");
  }
  // MuJoCo's offscreen framebuffer must fit the GL limits
  GLint max_rb = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
  GLint max_vp[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_vp);
  int limit = std::min<int>(max_rb > 0 ? max_rb : max_vp[0],
                            std::min(max_vp[0], max_vp[1]));
  if (limit > 0 && (width > limit || height > limit)) {
    OSMesaDestroyContext(ctx);
    ctx_ = nullptr;
    throw Error("render: resolution " + std::to_string(width) + "x" +
                std::to_string(height) + " exceeds the OpenGL limit of " +
                std::to_string(limit) + " pixels per side");
  }
}

GlContext::~GlContext() {
  if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

void GlContext::MakeCurrent() {
  auto* ctx = static_cast<OSMesaContext>(ctx_);
  if (OSMesaGetCurrentContext() == ctx) return;
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width_,
                         height_)) {
    throw Error("render: OSMesaMakeCurrent failed");
  }
}

}  // namespace kubir::render
