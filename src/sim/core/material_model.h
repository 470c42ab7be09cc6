#pragma once
// The material models, one table: every property of a hyperelastic model that the code outside
// its stress formulas reads (scene key, panel label, stress tensor shown, the substep rule's
// stiffening bound, GLSL id) is a row here. A new model adds a row, its stress and energy in
// core/elasticity.{h,cpp} and shaders/common/elasticity.glsl, and its tests (docs/EXTENDING.md).
#include <algorithm>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace mfem::sim {

// What a stiffening bound knows of a state (sim::stretchStiffening, sim::pointStiffening): e =
// max_i |sigma_i^2 - 1| over F's singular values sigma_1 >= sigma_2 >= sigma_3, an upper bound on
// sigma_1 (`largest`) and on sigma_1 sigma_2 (`cofactor`, the largest singular value of cof F), and
// the range [jMin, jMax] of J = det F. A body stretched by at most s everywhere knows only s
// (largest s, cofactor s^2, J in [sqrt(max(0, 2 - s^2))^3, s^3]); one point's F knows them exactly.
struct StretchBound {
  double e = 0.0;
  double largest = 1.0, cofactor = 1.0;
  double jMin = 1.0, jMax = 1.0;
  // StVK's largest principal stress |S| over lambda + 2 mu when known from F (>= 0), else < 0:
  // then only e bounds it, by 1.5 e.
  double stvkStress = -1.0;
  // The J terms' largest |J - target| over [jMin, jMax] (jMin <= jMax).
  double jDeviation(double target) const { return std::max(jMax - target, target - jMin); }
};

// Hyperelastic model of the strain pass: the first Piola-Kirchhoff stress P(F) each point's force
// matrix G_i = -V_i P(F_i) is made of (core/elasticity.h has the formulas). All models linearise
// to the same Lamé tangent at rest (lambda, mu from E and nu) unless their row says otherwise.
enum class MaterialModel { StVK, NeoHookean, Corotated };

struct MaterialModelInfo {
  MaterialModel model;
  const char* key;    // scene / --set spelling ("material.model"); elasticity.glsl's kModel<Key>
  const char* label;  // the panel's combo entry
  const char* stressName;  // the tensor whose von Mises the strain pass reports, for legends
  // Which tangent the model has at rest: models with the same value share a rest-spectrum estimate
  // (core/rest_spectrum.h); 0 = the Lamé tangent lambda, mu.
  int restTangent;
  // T(b) / T(rest): the bound on the tangent modulus of the model's elastic part (its largest
  // bilinear form over rank-one directions, as the Gershgorin rows of core/stiffness_rows.h read it)
  // in the state b, over its rest value (sim::stretchStiffening, sim::pointStiffening).
  double (*elasticStiffening)(double lambda, double mu, const StretchBound& b);
};

// Every model, in enum order (row i describes MaterialModel(i)).
std::span<const MaterialModelInfo> materialModels();
const MaterialModelInfo& info(MaterialModel model);
// The id of the model in GLSL (elasticity.glsl kModel<Key>, the MFEM_MATERIAL_MODEL define, the
// substep clock's uniform): its row index; ShaderTable.GlslModelIdsMatch checks the GLSL side.
int glslId(MaterialModel model);
// The model whose key is `key`, or nothing.
std::optional<MaterialModel> materialModelFromKey(std::string_view key);
// "\"stvk\", \"neohookean\" or ...": the keys for an error message.
std::string materialModelKeys();

}  // namespace mfem::sim
