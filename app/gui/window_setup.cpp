#include "app/gui/window_setup.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>

#include "imgui.h"
#include "backends/imgui_impl_opengl3.h"


namespace fieldlens::gui {

void LoopWaker::arm(bool on) {
  std::lock_guard lock(mutex_);
  armed_ = on;
}

void LoopWaker::wake() {
  std::lock_guard lock(mutex_);
  if (armed_) glfwPostEmptyEvent();
}

GlfwLibrary::GlfwLibrary(std::shared_ptr<LoopWaker> waker) : waker_(std::move(waker)) {
  glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "fieldlens: GLFW 0x%x: %s\n", code, text); });
  ok_ = glfwInit() == GLFW_TRUE;
  if (ok_) waker_->arm(true);
}

GlfwLibrary::~GlfwLibrary() {
  if (!ok_) return;
  waker_->arm(false);
  glfwTerminate();
}

ImGuiSession::ImGuiSession() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // our own settings file holds what matters
  ImGui::StyleColorsDark();
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);  // baked here, uploaded by the GL backend
}

ImGuiSession::~ImGuiSession() { ImGui::DestroyContext(); }

ImGuiGlBackend::ImGuiGlBackend() : ok_(ImGui_ImplOpenGL3_Init("#version 330 core")) {}

ImGuiGlBackend::~ImGuiGlBackend() {
  if (ok_) ImGui_ImplOpenGL3_Shutdown();
}

}  // namespace fieldlens::gui
