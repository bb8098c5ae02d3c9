#include "app/headless/headless_renderer.h"

#include "imgui.h"
#include "backends/imgui_impl_opengl3.h"

#include "app/render/gl.h"
#include "app/view/keys.h"

namespace fieldlens::headless {

void set_glfw_key_map(ImGuiIO& io) {
  namespace k = view::keys;
  io.KeyMap[ImGuiKey_Tab] = k::kTab;
  io.KeyMap[ImGuiKey_LeftArrow] = k::kLeft;
  io.KeyMap[ImGuiKey_RightArrow] = k::kRight;
  io.KeyMap[ImGuiKey_UpArrow] = k::kUp;
  io.KeyMap[ImGuiKey_DownArrow] = k::kDown;
  io.KeyMap[ImGuiKey_PageUp] = k::kPageUp;
  io.KeyMap[ImGuiKey_PageDown] = k::kPageDown;
  io.KeyMap[ImGuiKey_Home] = k::kHome;
  io.KeyMap[ImGuiKey_End] = k::kEnd;
  io.KeyMap[ImGuiKey_Insert] = k::kInsert;
  io.KeyMap[ImGuiKey_Delete] = k::kDelete;
  io.KeyMap[ImGuiKey_Backspace] = k::kBackspace;
  io.KeyMap[ImGuiKey_Space] = k::kSpace;
  io.KeyMap[ImGuiKey_Enter] = k::kEnter;
  io.KeyMap[ImGuiKey_Escape] = k::kEscape;
  io.KeyMap[ImGuiKey_A] = 'A';
  io.KeyMap[ImGuiKey_C] = 'C';
  io.KeyMap[ImGuiKey_V] = 'V';
  io.KeyMap[ImGuiKey_X] = 'X';
  io.KeyMap[ImGuiKey_Y] = 'Y';
  io.KeyMap[ImGuiKey_Z] = 'Z';
}

std::unique_ptr<HeadlessRenderer> HeadlessRenderer::create(int width, int height, std::string& error) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192) {
    error = "frame size must be between 16x16 and 8192x8192";
    return nullptr;
  }
  std::unique_ptr<HeadlessRenderer> r(new HeadlessRenderer);
  r->egl_ = EglContext::create(error);
  if (!r->egl_) return nullptr;
  r->width_ = width;
  r->height_ = height;
  glGenTextures(1, &r->colour_);
  glBindTexture(GL_TEXTURE_2D, r->colour_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &r->fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, r->fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, r->colour_, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    error = "headless framebuffer incomplete";
    return nullptr;
  }
  IMGUI_CHECKVERSION();
  ImGuiContext* previous = ImGui::GetCurrentContext();
  r->imgui_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(r->imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  set_glfw_key_map(io);
  ImGui::StyleColorsDark();
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    error = "ImGui OpenGL3 backend failed to initialise";
    return nullptr;
  }
  r->renderer_ = std::make_unique<frame::Frame>();
  if (previous) ImGui::SetCurrentContext(previous);
  return r;
}

HeadlessRenderer::~HeadlessRenderer() {
  if (egl_) egl_->make_current();
  if (imgui_) {
    ImGuiContext* previous = ImGui::GetCurrentContext();
    ImGui::SetCurrentContext(imgui_);
    renderer_.reset();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(imgui_);
    ImGui::SetCurrentContext(previous == imgui_ ? nullptr : previous);
  }
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (colour_) glDeleteTextures(1, &colour_);
}

ImGuiIO& HeadlessRenderer::io() {
  ImGui::SetCurrentContext(imgui_);
  return ImGui::GetIO();
}

view::UiRequests HeadlessRenderer::frame(view::ViewState& view, const view::ShowSource& source,
                                           const view::FrameStatus& status, float dt) {
  egl_->make_current();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
  io.DeltaTime = dt > 0 ? dt : 1.0f / 60.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  const view::UiRequests requests = renderer_->draw(view, source, status);
  ImGui::Render();
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
  if (partial_on_) {
    drawn_ = partial_.draw(*ImGui::GetDrawData(), renderer_->field(), width_, height_, false);
    return requests;
  }
  renderer_->draw_background(width_, height_);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  drawn_.assign(1, render::PixelRect{0, 0, width_, height_});
  return requests;
}

Image HeadlessRenderer::render(view::ViewState& view, const view::ShowSource& source,
                               const view::FrameStatus& status, int frames) {
  for (int i = 0; i < std::max(1, frames); ++i) frame(view, source, status);
  return read_pixels();
}

void HeadlessRenderer::finish() const {
  egl_->make_current();
  glFinish();
}

Image HeadlessRenderer::read_pixels() const {
  egl_->make_current();
  Image image;
  image.width = width_;
  image.height = height_;
  image.rgba.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4);
  glFinish();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  // GL rows are bottom-up; PNG rows top-down.
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < height_ / 2; ++y) {
    std::uint8_t* a = image.rgba.data() + static_cast<std::size_t>(y) * row;
    std::uint8_t* b = image.rgba.data() + static_cast<std::size_t>(height_ - 1 - y) * row;
    std::copy(a, a + row, tmp.data());
    std::copy(b, b + row, a);
    std::copy(tmp.data(), tmp.data() + row, b);
  }
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;  // opaque PNG
  return image;
}

}  // namespace fieldlens::headless
