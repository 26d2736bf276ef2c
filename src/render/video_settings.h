// What decides a video's frames and output, and the parsers of its
// command-line values (size, overlays; the camera is render/camera.h).
#ifndef KUBIR_RENDER_VIDEO_SETTINGS_H_
#define KUBIR_RENDER_VIDEO_SETTINGS_H_

#include <string>

#include "render/overlay.h"
#include "render/renderer.h"

namespace kubir::render {

struct VideoSettings {
  std::string path;         // MP4 file, or the folder for PNG frames
  bool png_frames = false;  // --frames DIR: path/frame_%06d.png
  int width = 1280, height = 720;
  double fps = 30;
  std::string camera = "track";  // a name ParseCameraSpec accepts
  Quality quality = Quality::kFast;
  OverlayFlags overlays;  // all on by default
  bool progress = false;  // progress bar on stderr (replay only; the runner
                          // draws its own)
};

// "WxH" with even W, H in 16..4096; throws kubir::Error otherwise.
void ParseVideoSize(const std::string& text, int* width, int* height);
// Switches off the named overlays: zmp, cop, support, com, forces,
// footsteps, text, all.
void DisableOverlays(const std::string& names, OverlayFlags* flags);

}  // namespace kubir::render

#endif  // KUBIR_RENDER_VIDEO_SETTINGS_H_
