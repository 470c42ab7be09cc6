#pragma once
// The material models, one table: every property of a hyperelastic model that the code outside
// its stress formulas reads (scene key, panel label, stress tensor shown, the substep rule's
// stiffening bound, GLSL id) is a row here. A new model adds a row, its stress and energy in
// core/elasticity.{h,cpp} and shaders/common/elasticity.glsl, and its tests (docs/EXTENDING.md).
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace mfem::sim {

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
  // T(s) / T(1): the bound on the tangent modulus of the model's elastic part at the largest
  // principal stretch s = sqrt(1 + e), e > 0, over its rest value (sim::stretchStiffening).
  double (*elasticStiffening)(double lambda, double mu, double e);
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
