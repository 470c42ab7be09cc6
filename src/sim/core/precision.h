#pragma once
// The CPU reference solver's precision, decided once: double everywhere (the GPU port is float).
#include <glm/glm.hpp>

namespace mfem::sim::core {

using Real = double;
using Vec3 = glm::dvec3;
using Mat3 = glm::dmat3;  // column-major like GLSL: M[c] is column c

}  // namespace mfem::sim::core
