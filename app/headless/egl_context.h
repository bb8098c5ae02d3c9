#pragma once
// A desktop GL 3.3 core context with no display and no surface (Mesa's surfaceless
// platform, llvmpipe): what `fieldlens render` and the tests draw into.
#include <memory>
#include <string>

namespace fieldlens::headless {

class EglContext {
 public:
  // nullptr and `error` set when EGL is unusable here.
  static std::unique_ptr<EglContext> create(std::string& error);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;
  bool make_current() const;

 private:
  EglContext() = default;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
};

}  // namespace fieldlens::headless
