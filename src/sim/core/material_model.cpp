#include "sim/core/material_model.h"

#include <algorithm>
#include <cmath>

namespace mfem::sim {
namespace {

// J's range at stretch s = sqrt(1 + e): [sqrt(max(0, 1 - e))^3, s^3] (equivalentStretch's definition
// bounds every singular value to [sqrt(max(0, 2 - s^2)), s]).
double jMax(double e) { return std::pow(1.0 + e, 1.5); }
double jMin(double e) { return std::pow(std::max(0.0, 1.0 - e), 1.5); }

// StVK: dP = dF S + F dS: the material part is at most s^2 M_el, the geometric part |S| at most
// (3 lambda / 2 + mu) e <= 1.5 M_el e. (The uniaxial (3 s^2 - 1) / 2 misses the geometric part: with
// it, a beam released from twice its size blows up below the limit.)
double stvkStiffening(double, double, double e) { return 1.0 + 2.5 * e; }

// Stable neo-Hookean: T(s) = mu + lam s^4 + lam s max|J - alpha| (mu F, lam cof F (x) cof F,
// lam (J - alpha) d cof F; |cof F| <= s^2, |d cof F| <= s), lam = lambda + mu, alpha = 1 + mu / lam;
// T(1) = lambda + 3 mu.
double neoHookeanStiffening(double lambda, double mu, double e) {
  const double s = std::sqrt(1.0 + e), s4 = (1.0 + e) * (1.0 + e);
  const double lam = lambda + mu, alpha = 1.0 + mu / lam;
  const double jTerm = std::max(std::abs(jMax(e) - alpha), std::abs(alpha - jMin(e)));
  return (mu + lam * s4 + lam * s * jTerm) / (lambda + 3.0 * mu);
}

// Fixed corotated: T(s) = 2 mu + lambda s^4 + lambda s max|J - 1| (2 mu (dF - dR) is at most 2 mu
// for the stretch modes); T(1) = lambda + 2 mu.
double corotatedStiffening(double lambda, double mu, double e) {
  const double s = std::sqrt(1.0 + e), s4 = (1.0 + e) * (1.0 + e);
  const double jTerm = std::max(jMax(e) - 1.0, 1.0 - jMin(e));
  return (2.0 * mu + lambda * s4 + lambda * s * jTerm) / (lambda + 2.0 * mu);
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
