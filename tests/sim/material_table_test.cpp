// Tests of src/sim/core/material_model.cpp: the one table every reader of a material model uses.
#include "sim/core/material_model.h"
#include "sim/core/settings.h"
#include "sim/core/step_policy.h"
#include "sim/scene.h"

#include <gtest/gtest.h>

#include <cmath>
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

TEST(MaterialTable, EveryStiffeningBoundIsOneAtRestAndGrowsWithStretch) {
  constexpr double kTolerance = 1e-12;
  Material m;
  const double lambda = lameLambda(m), mu = lameMu(m);
  for (const MaterialModelInfo& row : materialModels()) {
    EXPECT_NEAR(row.elasticStiffening(lambda, mu, 0.0), 1.0, kTolerance) << row.key;
    double last = 1.0;
    for (double e : {0.1, 0.5, 1.0, 3.0}) {
      const double t = row.elasticStiffening(lambda, mu, e);
      EXPECT_GT(t, last) << row.key << " e = " << e;
      last = t;
    }
    m.model = row.model;
    EXPECT_DOUBLE_EQ(stretchStiffening(m, 1.0), 1.0);
    EXPECT_GT(stretchStiffening(m, 1.5), 1.0);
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
