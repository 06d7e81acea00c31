#include "app/gui/gui_window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
// For GL's types and constants only: every call goes through a pointer from GLFW (gui_window.h).
#include <GL/gl.h>

#include <cstdio>
#include <cstdlib>

namespace droplab {

// The few legacy entry points that show a frame, from the window's own context.
struct GuiWindow::Gl {
  void (*Viewport)(GLint, GLint, GLsizei, GLsizei);
  void (*ClearColor)(GLfloat, GLfloat, GLfloat, GLfloat);
  void (*Clear)(GLbitfield);
  void (*RasterPos2f)(GLfloat, GLfloat);
  void (*PixelZoom)(GLfloat, GLfloat);
  void (*PixelStorei)(GLenum, GLint);
  void (*DrawPixels)(GLsizei, GLsizei, GLenum, GLenum, const void*);
  void (*MatrixMode)(GLenum);
  void (*LoadIdentity)();

  template <typename F>
  static bool Get(F& f, const char* name) {
    f = reinterpret_cast<F>(glfwGetProcAddress(name));
    return f != nullptr;
  }
  bool Load() {
    return Get(Viewport, "glViewport") && Get(ClearColor, "glClearColor") &&
           Get(Clear, "glClear") && Get(RasterPos2f, "glRasterPos2f") &&
           Get(PixelZoom, "glPixelZoom") && Get(PixelStorei, "glPixelStorei") &&
           Get(DrawPixels, "glDrawPixels") && Get(MatrixMode, "glMatrixMode") &&
           Get(LoadIdentity, "glLoadIdentity");
  }
};

namespace {
GuiWindow* Of(GLFWwindow* w) { return static_cast<GuiWindow*>(glfwGetWindowUserPointer(w)); }
std::string g_glfw_error;
void OnGlfwError(int, const char* what) { g_glfw_error = what ? what : ""; }
}  // namespace

std::unique_ptr<GuiWindow> GuiWindow::Open(int width, int height, bool fullscreen,
                                           const std::string& title, std::string* error) {
  glfwSetErrorCallback(OnGlfwError);
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    if (error) *error = "no display (DISPLAY is not set)";
    return nullptr;
  }
  if (!glfwInit()) {
    if (error) *error = "no display could be opened: " + g_glfw_error;
    return nullptr;
  }
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  GLFWmonitor* monitor = nullptr;
  if (fullscreen) {
    monitor = glfwGetPrimaryMonitor();
    if (const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr) {
      width = mode->width;
      height = mode->height;
    }
  }
  std::unique_ptr<GuiWindow> w(new GuiWindow());
  w->window_ = glfwCreateWindow(width, height, title.c_str(), monitor, nullptr);
  if (!w->window_) {
    if (error) *error = "the window could not be made: " + g_glfw_error;
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(w->window_);
  glfwSwapInterval(1);
  w->gl_ = std::make_unique<Gl>();
  if (!w->gl_->Load()) {
    if (error) *error = "the window's OpenGL lacks glDrawPixels";
    return nullptr;
  }
  glfwMakeContextCurrent(nullptr);
  glfwSetWindowUserPointer(w->window_, w.get());
  glfwSetCursorPosCallback(w->window_, OnCursor);
  glfwSetMouseButtonCallback(w->window_, OnButton);
  glfwSetScrollCallback(w->window_, OnScroll);
  glfwSetKeyCallback(w->window_, OnKey);
  glfwSetCharCallback(w->window_, OnChar);
  return w;
}

GuiWindow::~GuiWindow() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

bool GuiWindow::ShouldClose() const { return glfwWindowShouldClose(window_); }
void GuiWindow::RequestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

int GuiWindow::width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}

int GuiWindow::height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}

float GuiWindow::content_scale() const {
  float x = 1, y = 1;
  glfwGetWindowContentScale(window_, &x, &y);
  return x > 0 ? x : 1.0f;
}

void GuiWindow::Present(const Frame& f) {
  glfwMakeContextCurrent(window_);
  const Gl& gl = *gl_;
  const int w = width(), h = height();
  gl.Viewport(0, 0, w, h);
  gl.ClearColor(0, 0, 0, 1);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  if (!f.rgba.empty()) {
    // The frame's rows run top to bottom: start at the top left and step down.
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.RasterPos2f(-1, 1);
    gl.PixelZoom(1, -1);
    gl.DrawPixels(f.width, f.height, GL_RGBA, GL_UNSIGNED_BYTE, f.rgba.data());
  }
  glfwSwapBuffers(window_);
  glfwMakeContextCurrent(nullptr);  // the renderer's OSMesa context comes next (gl_context.h)
}

void GuiWindow::PollEvents() { glfwPollEvents(); }

WindowInput GuiWindow::TakeInput() {
  WindowInput in = input_;
  input_.wheel = 0;
  input_.double_click = false;
  input_.keys.clear();
  input_.chars.clear();
  return in;
}

// GLFW reports the cursor in window coordinates; the frames are in framebuffer pixels.
void GuiWindow::OnCursor(GLFWwindow* w, double x, double y) {
  int ww = 1, wh = 1;
  glfwGetWindowSize(w, &ww, &wh);
  GuiWindow* self = Of(w);
  self->input_.mouse_x = x * self->width() / std::max(ww, 1);
  self->input_.mouse_y = y * self->height() / std::max(wh, 1);
}

void GuiWindow::OnButton(GLFWwindow* w, int button, int action, int mods) {
  GuiWindow* self = Of(w);
  const bool down = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_LEFT) {
    self->input_.left_down = down;
    if (down) {
      const double now = glfwGetTime();
      if (self->last_click_ >= 0 && now - self->last_click_ < 0.35)
        self->input_.double_click = true;
      self->last_click_ = now;
    }
  }
  if (button == GLFW_MOUSE_BUTTON_RIGHT) self->input_.right_down = down;
  self->input_.ctrl = mods & GLFW_MOD_CONTROL;
  self->input_.shift = mods & GLFW_MOD_SHIFT;
}

void GuiWindow::OnScroll(GLFWwindow* w, double, double dy) { Of(w)->input_.wheel += dy; }

void GuiWindow::OnKey(GLFWwindow* w, int key, int, int action, int mods) {
  GuiWindow* self = Of(w);
  self->input_.ctrl = mods & GLFW_MOD_CONTROL;
  self->input_.shift = mods & GLFW_MOD_SHIFT;
  if (action == GLFW_PRESS || action == GLFW_REPEAT) self->input_.keys.push_back(key);
}

void GuiWindow::OnChar(GLFWwindow* w, unsigned codepoint) {
  Of(w)->input_.chars.push_back(codepoint);
}

}  // namespace droplab
