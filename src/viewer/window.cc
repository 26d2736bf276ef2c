#include "viewer/window.h"

// after window.h: Xlib's macros (Success, None...) would break Eigen's names
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>

#include <cstdlib>
#include <cstring>

#include "sim/error.h"

namespace kubir::viewer {

namespace {

// two left presses closer than this are a double click [s]
constexpr double kDoubleClick = 0.3;

std::string& GlfwError() {
  static std::string e;
  return e;
}

void OnGlfwError(int code, const char* what) {
  GlfwError() = std::string(what ? what : "") + " (GLFW error " +
                std::to_string(code) + ")";
}

Key KeyOf(int k) {
  switch (k) {
    case GLFW_KEY_ESCAPE:
      return Key::kEscape;
    case GLFW_KEY_SPACE:
      return Key::kSpace;
    case GLFW_KEY_PERIOD:
      return Key::kPeriod;
    case GLFW_KEY_COMMA:
      return Key::kComma;
    case GLFW_KEY_BACKSPACE:
      return Key::kBackspace;
    case GLFW_KEY_MINUS:
      return Key::kMinus;
    case GLFW_KEY_EQUAL:
      return Key::kEqual;
    case GLFW_KEY_0:
      return Key::kZero;
    case GLFW_KEY_UP:
      return Key::kUp;
    case GLFW_KEY_DOWN:
      return Key::kDown;
    case GLFW_KEY_LEFT:
      return Key::kLeft;
    case GLFW_KEY_RIGHT:
      return Key::kRight;
    case GLFW_KEY_X:
      return Key::kX;
    case GLFW_KEY_I:
      return Key::kI;
    case GLFW_KEY_K:
      return Key::kK;
    case GLFW_KEY_J:
      return Key::kJ;
    case GLFW_KEY_L:
      return Key::kL;
    case GLFW_KEY_LEFT_BRACKET:
      return Key::kLeftBracket;
    case GLFW_KEY_RIGHT_BRACKET:
      return Key::kRightBracket;
    case GLFW_KEY_C:
      return Key::kC;
    case GLFW_KEY_P:
      return Key::kP;
    case GLFW_KEY_R:
      return Key::kR;
    case GLFW_KEY_O:
      return Key::kO;
    case GLFW_KEY_G:
      return Key::kG;
    case GLFW_KEY_H:
      return Key::kH;
    case GLFW_KEY_HOME:
      return Key::kHome;
    case GLFW_KEY_END:
      return Key::kEnd;
    default:
      return Key::kNone;
  }
}

}  // namespace

struct Window::Impl {
  GLFWwindow* win = nullptr;
  Display* dpy = nullptr;
  ::Window xwin = 0;
  GC gc = nullptr;
  XImage* image = nullptr;
  std::vector<char> bgrx;  // the XImage's pixels (XDestroyImage frees none)
  int shift_r = 16, shift_g = 8, shift_b = 0;
  std::vector<InputEvent> events;
  double last_x = 0, last_y = 0, last_left = -1;
  bool seen_cursor = false;

  static Impl* Of(GLFWwindow* w) {
    return static_cast<Impl*>(glfwGetWindowUserPointer(w));
  }
  InputEvent Base(GLFWwindow* w) const {
    InputEvent e;
    e.shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
              glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    e.ctrl = glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
             glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    e.x = last_x, e.y = last_y;
    return e;
  }
};

Window::Window(int width, int height, const std::string& title)
    : impl_(new Impl), width_(width), height_(height) {
  glfwSetErrorCallback(OnGlfwError);
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    delete impl_;
    throw Error(
        "kubir view: no display (DISPLAY is not set): the viewer needs an X "
        "server; run it on a desktop, with ssh -X, or under xvfb-run");
  }
  if (!glfwInit()) {
    delete impl_;
    throw Error("kubir view: cannot open the display '" + std::string(display) +
                "': " + GlfwError() +
                "; run it on a desktop, with ssh -X, or under xvfb-run");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  Impl& s = *impl_;
  s.win = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!s.win) {
    const std::string e = GlfwError();
    glfwTerminate();
    delete impl_;
    throw Error("kubir view: cannot open a window: " + e);
  }
  s.dpy = glfwGetX11Display();
  s.xwin = glfwGetX11Window(s.win);
  XWindowAttributes wa;
  XGetWindowAttributes(s.dpy, s.xwin, &wa);
  if (wa.depth < 24 || !wa.visual || wa.visual->c_class != TrueColor) {
    glfwDestroyWindow(s.win);
    glfwTerminate();
    delete impl_;
    throw Error("kubir view: the display's visual has depth " +
                std::to_string(wa.depth) +
                " (24-bit TrueColor needed; under Xvfb: -screen 0 "
                "1920x1080x24)");
  }
  auto shift_of = [](unsigned long mask) {
    int sft = 0;
    while (mask && !(mask & 1)) mask >>= 1, ++sft;
    return sft;
  };
  s.shift_r = shift_of(wa.visual->red_mask);
  s.shift_g = shift_of(wa.visual->green_mask);
  s.shift_b = shift_of(wa.visual->blue_mask);
  s.gc = XCreateGC(s.dpy, s.xwin, 0, nullptr);
  s.bgrx.resize(static_cast<size_t>(width) * height * 4);
  s.image = XCreateImage(s.dpy, wa.visual, wa.depth, ZPixmap, 0, s.bgrx.data(),
                         width, height, 32, 0);

  glfwSetWindowUserPointer(s.win, impl_);
  glfwSetKeyCallback(s.win,
                     [](GLFWwindow* w, int key, int, int action, int mods) {
                       if (action == GLFW_RELEASE) return;
                       Impl* me = Impl::Of(w);
                       InputEvent e = me->Base(w);
                       e.type = InputEvent::Type::kKey;
                       e.key = KeyOf(key);
                       e.shift = (mods & GLFW_MOD_SHIFT) != 0;
                       e.ctrl = (mods & GLFW_MOD_CONTROL) != 0;
                       if (e.key != Key::kNone) me->events.push_back(e);
                     });
  glfwSetMouseButtonCallback(s.win, [](GLFWwindow* w, int button, int action,
                                       int mods) {
    Impl* me = Impl::Of(w);
    InputEvent e = me->Base(w);
    e.type = InputEvent::Type::kButton;
    e.button = button == GLFW_MOUSE_BUTTON_LEFT    ? 0
               : button == GLFW_MOUSE_BUTTON_RIGHT ? 1
                                                   : 2;
    e.press = action == GLFW_PRESS;
    e.shift = (mods & GLFW_MOD_SHIFT) != 0;
    e.ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    if (e.press && e.button == 0) {
      const double now = glfwGetTime();
      e.double_click = me->last_left >= 0 && now - me->last_left < kDoubleClick;
      me->last_left = e.double_click ? -1 : now;
    }
    me->events.push_back(e);
  });
  glfwSetCursorPosCallback(s.win, [](GLFWwindow* w, double x, double y) {
    Impl* me = Impl::Of(w);
    InputEvent e = me->Base(w);
    e.type = InputEvent::Type::kMove;
    e.dx = me->seen_cursor ? x - me->last_x : 0;
    e.dy = me->seen_cursor ? y - me->last_y : 0;
    me->last_x = e.x = x;
    me->last_y = e.y = y;
    me->seen_cursor = true;
    me->events.push_back(e);
  });
  glfwSetScrollCallback(s.win, [](GLFWwindow* w, double dx, double dy) {
    Impl* me = Impl::Of(w);
    InputEvent e = me->Base(w);
    e.type = InputEvent::Type::kScroll;
    e.dx = dx, e.dy = dy;
    me->events.push_back(e);
  });
}

Window::~Window() {
  Impl& s = *impl_;
  if (s.image) {
    s.image->data = nullptr;  // the vector's, not Xlib's
    XDestroyImage(s.image);
  }
  if (s.gc) XFreeGC(s.dpy, s.gc);
  glfwDestroyWindow(s.win);
  glfwTerminate();
  delete impl_;
}

void Window::Show(const unsigned char* rgb) {
  Impl& s = *impl_;
  const size_t n = static_cast<size_t>(width_) * height_;
  auto* out = reinterpret_cast<unsigned int*>(s.bgrx.data());
  for (size_t i = 0; i < n; ++i) {
    const unsigned char* p = rgb + 3 * i;
    out[i] = (static_cast<unsigned int>(p[0]) << s.shift_r) |
             (static_cast<unsigned int>(p[1]) << s.shift_g) |
             (static_cast<unsigned int>(p[2]) << s.shift_b);
  }
  XPutImage(s.dpy, s.xwin, s.gc, s.image, 0, 0, 0, 0, width_, height_);
  XFlush(s.dpy);
}

std::vector<InputEvent> Window::Poll() {
  glfwPollEvents();
  std::vector<InputEvent> out;
  out.swap(impl_->events);
  if (glfwWindowShouldClose(impl_->win)) {
    InputEvent e;
    e.type = InputEvent::Type::kClose;
    out.push_back(e);
  }
  return out;
}

bool Window::closed() const { return glfwWindowShouldClose(impl_->win); }

bool Window::Gamepad(double* left_x, double* left_y, double* right_x) const {
  for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST; ++j) {
    GLFWgamepadstate st;
    if (!glfwJoystickIsGamepad(j) || !glfwGetGamepadState(j, &st)) continue;
    *left_x = st.axes[GLFW_GAMEPAD_AXIS_LEFT_X];
    *left_y = st.axes[GLFW_GAMEPAD_AXIS_LEFT_Y];
    *right_x = st.axes[GLFW_GAMEPAD_AXIS_RIGHT_X];
    return true;
  }
  return false;
}

}  // namespace kubir::viewer
