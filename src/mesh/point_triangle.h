#pragma once
// Euclidean distance from point p to the (closed, solid) triangle abc.
#include <glm/glm.hpp>

namespace mfem::mesh {

double pointTriangleDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

}  // namespace mfem::mesh
