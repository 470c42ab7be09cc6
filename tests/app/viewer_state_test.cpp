// The Rendering panel's choices as a scene's render object: what Save scene writes (viewDefaults)
// and what opening it gives back; no GL needed.
#include "app/viewer_state.h"

#include <gtest/gtest.h>

using namespace mfem;

TEST(ViewerState, ChoosingAScalarLoadsItsPreset) {
  app::ViewerState state;
  app::chooseScalar(state, app::ScalarChoice::VonMises);
  EXPECT_EQ(state.transferPreset, int(render::TransferPreset::Stress));
  app::chooseScalar(state, app::ScalarChoice::Distance);
  EXPECT_EQ(state.transferPreset, int(render::TransferPreset::Tissue));
  EXPECT_EQ(state.transferPoints.size(), app::presetPoints(render::TransferPreset::Tissue).size());
  state.transferPoints[0].rgba = {0, 0, 1, 1};  // the user's own colours survive a scalar change
  app::chooseScalar(state, app::ScalarChoice::VonMises);
  EXPECT_EQ(state.scalar, app::ScalarChoice::VonMises);
  EXPECT_EQ(state.transferPoints[0].rgba, glm::vec4(0, 0, 1, 1));
}

TEST(ViewerState, SavedViewKeepsTheUsersTransferPointsAndNothingElseWhenUnedited) {
  app::ViewerState state;
  app::chooseScalar(state, app::ScalarChoice::StrainEnergy);
  state.opticalDepth = 7.0f;
  state.render.mode = render::Mode::VolumeSurface;
  state.render.lighting.enabled = false;
  sim::ViewDefaults v = app::viewDefaults(state);
  EXPECT_EQ(v.mode, "volume+surface");
  EXPECT_EQ(v.scalar, "strainEnergy");
  EXPECT_EQ(v.transfer, "stress");
  EXPECT_EQ(v.opticalDepth, 7.0);
  EXPECT_FALSE(v.lighting);
  EXPECT_TRUE(v.transferPoints.empty());  // the preset's own points: the name says it all
  state.transferPoints[1].rgba = {0.1f, 0.2f, 0.3f, 0.4f};  // the user edits a point
  v = app::viewDefaults(state);
  ASSERT_EQ(v.transferPoints.size(), state.transferPoints.size());
  EXPECT_FLOAT_EQ(float(v.transferPoints[1][1]), 0.1f);
  EXPECT_FLOAT_EQ(float(v.transferPoints[1][4]), 0.4f);
}
