#pragma once
// The one include for OpenGL in this project: GLEW's loader (core profile 4.5 functions).
#include <GL/glew.h>
