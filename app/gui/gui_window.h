#pragma once
// The window of `droplab gui` (GLFW). It only shows frames that the offscreen renderer made
// (render/frame_renderer.h, OSMesa), so that what the window shows is, byte for byte, what
// sessions, recordings and screenshots hold: the window's own OpenGL context (GLX) is used for
// one textured quad and nothing else, through entry points asked of GLFW, never linked, since
// the program's GL symbols are OSMesa's. It collects the mouse and keyboard for the caller.
#include <memory>
#include <string>
#include <vector>

#include "render/frame_renderer.h"

struct GLFWwindow;

namespace droplab {

// What happened since the last TakeInput: the state of the mouse, and the events.
struct WindowInput {
  double mouse_x = -1, mouse_y = -1;  // framebuffer pixels, y down; -1 outside the window
  bool left_down = false, right_down = false;
  double wheel = 0;             // scroll steps, up positive
  bool double_click = false;    // of the left button
  std::vector<int> keys;        // GLFW key codes pressed (and repeated)
  std::vector<unsigned> chars;  // typed text, Unicode code points
  bool ctrl = false, shift = false;
};

class GuiWindow {
 public:
  // nullptr and the reason in `error` when there is no display or no OpenGL for it.
  static std::unique_ptr<GuiWindow> Open(int width, int height, bool fullscreen,
                                         const std::string& title, std::string* error);
  ~GuiWindow();
  GuiWindow(const GuiWindow&) = delete;
  GuiWindow& operator=(const GuiWindow&) = delete;

  bool ShouldClose() const;
  void RequestClose();
  // Framebuffer size in pixels (the window's size times its content scale on a HiDPI screen),
  // and that scale, which the panels' fonts and sizes follow.
  int width() const;
  int height() const;
  float content_scale() const;
  // Shows the frame (stretched when it does not have the framebuffer's size, for the one frame
  // after a resize) and swaps; waits for the display's refresh when `vsync` was asked.
  void Present(const Frame& frame);
  void PollEvents();
  WindowInput TakeInput();

 private:
  GuiWindow() = default;
  struct Gl;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<Gl> gl_;
  WindowInput input_;
  double last_click_ = -1;
  static void OnCursor(GLFWwindow* w, double x, double y);
  static void OnButton(GLFWwindow* w, int button, int action, int mods);
  static void OnScroll(GLFWwindow* w, double dx, double dy);
  static void OnKey(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void OnChar(GLFWwindow* w, unsigned codepoint);
};

}  // namespace droplab
