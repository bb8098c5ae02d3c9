#pragma once
// GLFW 3.3's X11/GLX accessors (glfw3native.h's own declarations), which that header gives
// only together with <X11/extensions/Xrandr.h>, not installed here.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <GL/glx.h>

extern "C" {
GLFWAPI Display* glfwGetX11Display(void);
GLFWAPI Window glfwGetX11Window(GLFWwindow* window);
GLFWAPI GLXWindow glfwGetGLXWindow(GLFWwindow* window);
}
