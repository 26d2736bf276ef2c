#include "render/video_settings.h"

#include <cstdio>
#include <sstream>

#include "sim/mujoco_handles.h"

namespace kubir::render {

namespace {

constexpr int kMinSize = 16, kMaxSize = 4096;  // outputs.video.width range

}  // namespace

void ParseVideoSize(const std::string& text, int* width, int* height) {
  int w = 0, h = 0;
  char tail;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2 ||
      w < kMinSize || h < kMinSize || w > kMaxSize || h > kMaxSize || w % 2 ||
      h % 2) {
    throw Error("--size '" + text +
                "': expected WIDTHxHEIGHT, even numbers in 16..4096, e.g. "
                "1280x720");
  }
  *width = w;
  *height = h;
}

void DisableOverlays(const std::string& names, OverlayFlags* f) {
  std::stringstream ss(names);
  std::string n;
  while (std::getline(ss, n, ',')) {
    if (n == "all") {
      *f = OverlayFlags::None();
    } else if (n == "zmp") {
      f->zmp = false;
    } else if (n == "cop") {
      f->cop = false;
    } else if (n == "support") {
      f->support_polygon = false;
    } else if (n == "com") {
      f->com = false;
    } else if (n == "forces") {
      f->forces = false;
    } else if (n == "footsteps") {
      f->footsteps = false;
    } else if (n == "text") {
      f->text = false;
    } else if (!n.empty()) {
      throw Error("--no-overlay '" + n +
                  "': unknown overlay; valid: zmp, cop, support, com, "
                  "forces, footsteps, text, all");
    }
  }
}

}  // namespace kubir::render
