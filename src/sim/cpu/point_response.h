#pragma once
// One sample point's response to a deformed state: the deformation gradient from its neighbour
// lists, then elasticity.h's pointResponse (stress, force matrix, energy density, von Mises, det F,
// stretch). Every C++ site that needs any of these per point calls the two functions here;
// shaders/common/point_response.glsl is the GLSL twin (docs/DESIGN.md section 2).
#include "sim/cpu/elasticity.h"
#include "sim/cpu/precompute.h"
#include "sim/settings.h"

#include <cstdint>
#include <vector>

namespace mfem::sim::cpu {

// F_i = sum_{j in N(i)} (x_j - x_i) d_ij^T over data's forward list (Eq. 9 in the d_ij form).
// x: #N deformed positions (world, m); i < #N. The rest state gives F = I up to rounding.
Mat3 deformationGradient(const PointData& data, const std::vector<Vec3>& x, std::uint32_t i);

// pointResponse(deformationGradient(data, x, i), V_i, Lamé parameters and kv of `material`).
PointResponse pointResponse(const PointData& data, const std::vector<Vec3>& x, std::uint32_t i,
                            const Material& material);

}  // namespace mfem::sim::cpu
