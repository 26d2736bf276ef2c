// The viewer's window: GLFW without a GL context (GLFW_NO_API); the frames
// are drawn offscreen by MuJoCo (OSMesa, render/renderer.h: the same pixels
// as screenshots and recordings) and shown with Xlib's XPutImage, so no
// second OpenGL library meets OSMesa in the process. Input arrives as
// events named as in controls.h.
#ifndef KUBIR_VIEWER_WINDOW_H_
#define KUBIR_VIEWER_WINDOW_H_

#include <string>
#include <vector>

#include "viewer/controls.h"

struct GLFWwindow;

namespace kubir::viewer {

struct InputEvent {
  enum class Type { kKey, kButton, kMove, kScroll, kClose };
  Type type = Type::kKey;
  Key key = Key::kNone;  // kKey (press or repeat)
  bool shift = false, ctrl = false;
  int button = 0;  // kButton: 0 left, 1 right, 2 middle
  bool press = false;
  bool double_click = false;  // a left press soon after the last one
  double x = 0, y = 0;        // cursor [px from the top left]
  double dx = 0, dy = 0;      // kMove: since the last move; kScroll: offset
};

class Window {
 public:
  // Throws kubir::Error with one clear message when there is no display
  // (no DISPLAY, no X server) or the window cannot be made.
  Window(int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // rgb: width x height x 3, top row first
  void Show(const unsigned char* rgb);
  // pending events (glfwPollEvents)
  std::vector<InputEvent> Poll();
  bool closed() const;
  // the first gamepad GLFW knows (a mapped joystick): its left stick and
  // its right stick's x (GLFW's axes); false when there is none
  bool Gamepad(double* left_x, double* left_y, double* right_x) const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Impl;
  Impl* impl_;
  int width_, height_;
};

}  // namespace kubir::viewer

#endif  // KUBIR_VIEWER_WINDOW_H_
