#pragma once
// Layering fixture: view including GLFW.
#include <GLFW/glfw3.h>
