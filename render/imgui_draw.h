#pragma once
// Draws Dear ImGui's draw data into the current GL 3.3 core context: a small renderer of our own,
// because Debian's prebuilt OpenGL3 backend looks for a GL loader that an OSMesa context does not
// have. Create and use it on the thread that owns the context, after ImGui::CreateContext().
struct ImDrawData;

namespace droplab {

class ImGuiDraw {
 public:
  ImGuiDraw();  // uploads ImGui's font atlas; the context must be current
  ~ImGuiDraw();
  ImGuiDraw(const ImGuiDraw&) = delete;
  ImGuiDraw& operator=(const ImGuiDraw&) = delete;
  void Draw(const ImDrawData* data, int width, int height);

 private:
  unsigned program_ = 0, vao_ = 0, vbo_ = 0, ebo_ = 0, font_ = 0;
};

}  // namespace droplab
