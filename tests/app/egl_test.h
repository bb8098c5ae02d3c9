#pragma once
// A test that needs a current GL context but no window: a headless EGL one for each test, the
// test skipped (saying why) where there is none. Base: ::testing::Test or a TestWithParam.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "app/headless/egl_context.h"

namespace fieldlens {

template <class Base = ::testing::Test>
class WithEgl : public Base {
 protected:
  void SetUp() override {
    std::string error;
    egl_ = headless::EglContext::create(error);
    if (!egl_) GTEST_SKIP() << "no headless EGL here: " << error;
  }
  std::unique_ptr<headless::EglContext> egl_;
};

}  // namespace fieldlens
