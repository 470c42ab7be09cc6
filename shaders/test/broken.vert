// Deliberately broken: the error is on line 4 of broken_include.glsl (loader location test).
#include "broken_include.glsl"
void main() { gl_Position = vec4(f()); }
