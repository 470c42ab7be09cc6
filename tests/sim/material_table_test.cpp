// Tests of src/sim/core/material_model.cpp: the one table every reader of a material model uses.
#include "sim/core/material_model.h"
#include "sim/core/elasticity.h"
#include "sim/core/settings.h"
#include "sim/core/step_policy.h"
#include "sim/scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>

namespace mfem::sim {
namespace {

TEST(MaterialTable, RowsAreInEnumOrderWithUniqueKeysThatRoundTrip) {
  std::set<std::string> keys;
  for (std::size_t i = 0; i < materialModels().size(); ++i) {
    const MaterialModelInfo& row = materialModels()[i];
    EXPECT_EQ(int(row.model), int(i));
    EXPECT_EQ(glslId(row.model), int(i));
    EXPECT_TRUE(keys.insert(row.key).second) << row.key;
    EXPECT_EQ(materialModelFromKey(row.key), row.model);
    EXPECT_NE(std::string(row.label), "");
    EXPECT_NE(std::string(row.stressName), "");
  }
  EXPECT_FALSE(materialModelFromKey("mooney").has_value());
  EXPECT_FALSE(materialModelFromKey("").has_value());
}

// What a stretch s allows (stretchStiffening's bound), e = s^2 - 1.
StretchBound uniformBound(double e) {
  const double s = std::sqrt(1.0 + e);
  return {e, s, s * s, std::pow(std::max(0.0, 1.0 - e), 1.5), s * s * s};
}

TEST(MaterialTable, EveryStiffeningBoundIsOneAtRestAndGrowsWithStretch) {
  constexpr double kTolerance = 1e-12;
  Material m;
  const double lambda = lameLambda(m), mu = lameMu(m);
  for (const MaterialModelInfo& row : materialModels()) {
    EXPECT_NEAR(row.elasticStiffening(lambda, mu, StretchBound{}), 1.0, kTolerance) << row.key;
    EXPECT_NEAR(row.elasticStiffening(lambda, mu, uniformBound(0.0)), 1.0, kTolerance) << row.key;
    double last = 1.0;
    for (double e : {0.1, 0.5, 1.0, 3.0}) {
      const double t = row.elasticStiffening(lambda, mu, uniformBound(e));
      EXPECT_GT(t, last) << row.key << " e = " << e;
      last = t;
    }
    m.model = row.model;
    EXPECT_DOUBLE_EQ(stretchStiffening(m, 1.0), 1.0);
    EXPECT_GT(stretchStiffening(m, 1.5), 1.0);
  }
}

// F = R diag(s) Q^T from three stretches and two rotations about skew axes.
core::Mat3 stretched(double s1, double s2, double s3, double angle) {
  const glm::dmat3 r = glm::dmat3(glm::rotate(glm::dmat4(1.0), angle, glm::normalize(glm::dvec3(1, 2, 3))));
  const glm::dmat3 q = glm::dmat3(glm::rotate(glm::dmat4(1.0), -0.7 * angle, glm::normalize(glm::dvec3(-2, 1, 1))));
  return r * glm::dmat3(glm::dvec3(s1, 0, 0), glm::dvec3(0, s2, 0), glm::dvec3(0, 0, s3)) * glm::transpose(q);
}

TEST(MaterialTable, PointStiffeningIsOneForRotationsAndAtMostTheStretchBound) {
  for (const MaterialModelInfo& row : materialModels()) {
    Material m;
    m.model = row.model;
    m.kv = 0.5 * m.E;  // the volume term's bound too
    EXPECT_DOUBLE_EQ(pointStiffening(m, stretched(1, 1, 1, 0.0)), 1.0) << row.key;
    EXPECT_NEAR(pointStiffening(m, stretched(1, 1, 1, 2.1)), 1.0, 1e-9) << row.key << ": a rotation";
    // A uniform dilatation is the stretch bound's own worst case: the two agree, but for StVK's |S|,
    // which F gives exactly ((3 lambda / 2 + mu) e) where the stretch bound takes 1.5 M_el e.
    const double dilated = pointStiffening(m, stretched(1.3, 1.3, 1.3, 0.4));
    if (row.model == MaterialModel::StVK) {
      EXPECT_LT(dilated, stretchStiffening(m, 1.3)) << row.key;
    } else {
      EXPECT_NEAR(dilated, stretchStiffening(m, 1.3), 1e-9) << row.key;
    }
    for (const glm::dvec3 s : {glm::dvec3(1.2, 0.95, 0.9), glm::dvec3(1.05, 1.0, 0.97), glm::dvec3(0.8, 1.1, 1.0),
                               glm::dvec3(2.0, 0.7, 0.7), glm::dvec3(0.5, 0.6, 0.9)}) {
      const core::Mat3 F = stretched(s.x, s.y, s.z, 0.9);
      const double point = pointStiffening(m, F), bound = stretchStiffening(m, core::equivalentStretch(F));
      EXPECT_GE(point, 1.0) << row.key;
      EXPECT_LE(point, bound * (1.0 + 1e-12)) << row.key << " at stretches " << s.x << ", " << s.y << ", " << s.z;
    }
  }
  Material m;
  m.model = MaterialModel::NeoHookean;
  // A nearly isochoric stretch (the sagging liver's state): sigma_1 sigma_2 ~ sqrt(s) and J ~ 1, where the
  // stretch bound takes s^2 and the J range a stretch s allows.
  const core::Mat3 F = stretched(1.1, 1.0 / std::sqrt(1.1), 1.0 / std::sqrt(1.1), 0.3);
  EXPECT_LT(pointStiffening(m, F) - 1.0, 0.5 * (stretchStiffening(m, 1.1) - 1.0));
  EXPECT_TRUE(std::isnan(pointStiffening(m, core::Mat3(std::nan("")))));
}

TEST(MaterialTable, PointStiffeningBoundsTheTangentOverRankOneDirections) {
  // Central differences of P(F) (the force matrix -G / V, volume term included) along unit rank-one
  // Y = b m^T, read along unit rank-one X = a n^T: |X : dP[Y]| over the rest P-wave modulus never
  // exceeds pointStiffening(F), the per-point factor the Gershgorin rows take (core/stiffness_rows.h).
  // Sampled, so a pass does not prove the bound; a wrong derivation shows as a failure.
  auto unit = [](std::uint32_t& seed) {
    glm::dvec3 v;
    for (int c = 0; c < 3; ++c) {
      seed = seed * 1664525u + 1013904223u;
      v[c] = double(seed >> 8) / double(1u << 24) - 0.5;
    }
    return glm::normalize(v);
  };
  for (const MaterialModelInfo& row : materialModels()) {
    for (const double kv : {0.0, 1.0e4}) {
      Material m;
      m.model = row.model;
      m.nu = 0.45;
      m.kv = kv;
      const double lambda = lameLambda(m), mu = lameMu(m), m0 = pWaveModulus(m);
      auto stress = [&](const core::Mat3& F) {
        return -core::pointResponse(F, 1.0, m.model, lambda, mu, m.kv).forceMatrix;
      };
      std::uint32_t seed = 7;
      for (const glm::dvec3 s : {glm::dvec3(1.1, 0.96, 0.95), glm::dvec3(1.4, 0.9, 0.85), glm::dvec3(0.9, 0.9, 1.2),
                                 glm::dvec3(1.3, 1.2, 1.1), glm::dvec3(0.7, 0.8, 0.9)}) {
        const core::Mat3 F = stretched(s.x, s.y, s.z, 1.1);
        const double bound = pointStiffening(m, F);
        double largest = 0.0;
        for (int k = 0; k < 400; ++k) {
          const core::Mat3 X = glm::outerProduct(unit(seed), unit(seed));
          const core::Mat3 Y = glm::outerProduct(unit(seed), unit(seed));
          constexpr double kStep = 1e-6;
          const core::Mat3 dP = (stress(F + kStep * Y) - stress(F - kStep * Y)) / (2.0 * kStep);
          double form = 0.0;
          for (int c = 0; c < 3; ++c) form += glm::dot(X[c], dP[c]);
          largest = std::max(largest, std::abs(form) / m0);
        }
        EXPECT_LE(largest, bound * (1.0 + 1e-6)) << row.key << " kv " << kv << " at stretches " << s.x << ", " << s.y
                                                 << ", " << s.z;
        // The floor stretchStiffening / kPointTrust can lift the bound above the tangent's scale.
        EXPECT_GT(largest, 0.15 * bound) << row.key << ": the sampled directions reach the tangent's scale";
      }
    }
  }
}

TEST(MaterialTable, SceneKeysAreTheTablesAndAnUnknownOneListsThem) {
  for (const MaterialModelInfo& row : materialModels()) {
    Settings s;
    applyOverride(s, std::string("material.model=") + row.key);
    EXPECT_EQ(s.material.model, row.model);
  }
  Settings s;
  try {
    applyOverride(s, "material.model=mooney");
    FAIL() << "an unknown model was accepted";
  } catch (const std::exception& e) {
    for (const MaterialModelInfo& row : materialModels())
      EXPECT_NE(std::string(e.what()).find(std::string("\"") + row.key + "\""), std::string::npos) << e.what();
  }
}

TEST(StepPolicy, TheGuardCarriesTheSettingsAtTheLimitAndResplitsNeverExceedIt) {
  Settings s;
  s.drag = true;
  const StabilityScale scale{0.002, 4.0e6};
  const InFrameGuard g = inFrameGuard(s, scale);
  EXPECT_EQ(g.spectralSafety, kInFrameSpectralSafety);
  EXPECT_EQ(stiffeningMaterial(s.material).modelId, glslId(s.material.model));
  EXPECT_EQ(g.dragOmegaSquared, s.dragStiffness);
  EXPECT_EQ(g.restOmegaSquared, scale.restOmegaSquared);
  EXPECT_DOUBLE_EQ(g.pWaveSpeed, pWaveSpeed(s.material));
  // resplitDt: the rest of the frame in equal substeps no longer than the stable one.
  const double left = 0.01, dt = 0.004;
  for (double stable : {0.0031, 0.0007}) {
    const double h = resplitDt(dt, left, stable);
    EXPECT_LE(h, std::min(dt, stable) * (1 + 1e-12));
    const double n = left / h;
    EXPECT_NEAR(n, std::round(n), 1e-9) << "the frame's rest splits evenly";
  }
  EXPECT_EQ(resplitDt(dt, left, 0.005), dt);  // a stable step above the current one changes nothing
  EXPECT_EQ(resplitDt(dt, left, 0.0049), dt);
}

}  // namespace
}  // namespace mfem::sim
