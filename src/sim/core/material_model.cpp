#include "sim/core/material_model.h"

#include <algorithm>
#include <cmath>

namespace mfem::sim {
namespace {

// StVK: dP[Y] = Y S + F dS[Y]: over unit rank-one X, Y the material part X : F C[sym(F^T Y)] is at
// most sigma_1^2 M_el (F^T X is rank one, of norm <= sigma_1), the geometric part X : Y S at most
// |S| (its largest principal value), which e bounds by (3 lambda / 2 + mu) e <= 1.5 M_el e.
// (The uniaxial (3 s^2 - 1) / 2 misses the geometric part: with it, a beam released from twice its
// size blows up below the limit.)
double stvkStiffening(double, double, const StretchBound& b) {
  return b.largest * b.largest + (b.stvkStress >= 0.0 ? b.stvkStress : 1.5 * b.e);
}

// Stable neo-Hookean, P = mu F + lam (J - alpha) cof F, lam = lambda + mu, alpha = 1 + mu / lam:
// dP[Y] = mu Y + lam (cof F : Y) cof F + lam (J - alpha) D^2 det(F)[., Y]. Over unit rank-one
// X = a n^T, Y = b m^T: |X : Y| <= 1; |cof F : X| <= sigma_1 sigma_2 (cof F's largest singular
// value); D^2 det(F)[X, Y] = (a x b) . F (n x m), at most sigma_1. So
// T = mu + lam cofactor^2 + lam largest max|J - alpha|, T(rest) = lambda + 3 mu.
double neoHookeanStiffening(double lambda, double mu, const StretchBound& b) {
  const double lam = lambda + mu, alpha = 1.0 + mu / lam;
  return (mu + lam * b.cofactor * b.cofactor + lam * b.largest * b.jDeviation(alpha)) / (lambda + 3.0 * mu);
}

// Fixed corotated: T = 2 mu + lambda cofactor^2 + lambda largest max|J - 1| (2 mu (dF - dR) is at
// most 2 mu for the stretch modes; the J term as the neo-Hookean's); T(rest) = lambda + 2 mu.
double corotatedStiffening(double lambda, double mu, const StretchBound& b) {
  return (2.0 * mu + lambda * b.cofactor * b.cofactor + lambda * b.largest * b.jDeviation(1.0)) / (lambda + 2.0 * mu);
}

constexpr MaterialModelInfo kModels[] = {
    {MaterialModel::StVK, "stvk", "St Venant-Kirchhoff", "second Piola-Kirchhoff S", 0, stvkStiffening},
    {MaterialModel::NeoHookean, "neohookean", "stable neo-Hookean", "Kirchhoff tau", 0, neoHookeanStiffening},
    {MaterialModel::Corotated, "corotated", "fixed corotated", "Kirchhoff tau", 0, corotatedStiffening},
};

constexpr bool rowsInEnumOrder() {
  for (std::size_t i = 0; i < std::size(kModels); ++i)
    if (int(kModels[i].model) != int(i)) return false;
  return true;
}
static_assert(rowsInEnumOrder(), "materialModels(): row i must describe MaterialModel(i)");

}  // namespace

std::span<const MaterialModelInfo> materialModels() { return kModels; }

const MaterialModelInfo& info(MaterialModel model) { return kModels[std::size_t(model)]; }

int glslId(MaterialModel model) { return int(model); }

std::optional<MaterialModel> materialModelFromKey(std::string_view key) {
  for (const MaterialModelInfo& m : kModels)
    if (key == m.key) return m.model;
  return std::nullopt;
}

std::string materialModelKeys() {
  std::string keys;
  for (std::size_t i = 0; i < std::size(kModels); ++i)
    keys += (i == 0 ? "" : i + 1 == std::size(kModels) ? " or " : ", ") + std::string("\"") + kModels[i].key + "\"";
  return keys;
}

}  // namespace mfem::sim
