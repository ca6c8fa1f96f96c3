#pragma once
// The one OpenGL header of the program: glad's 3.3 core loader. Every GL call goes through its
// function pointers, so the same code runs under GLFW's libGL and under OSMesa.
#include <glad/gl.h>
