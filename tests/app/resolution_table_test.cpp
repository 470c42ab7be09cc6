// The Simulation panel's note on the resolution trade (src/app/resolution_table.cpp).
#include "app/paths.h"
#include "app/resolution_table.h"
#include "temp_dir.h"

#include <fstream>

using namespace mfem;

TEST(ResolutionTable, ReadsTheSweepAndFindsTheNearestCountByRatio) {
  test::TempDir dir;
  const std::filesystem::path csv = dir.path() / "sweep.csv";
  std::ofstream(csv) << "case,render_vertices,requested,points,substeps,cpu_ms_per_frame,gpu_ms_per_frame,gpu_map_ms,"
                        "max_u_error_pct,l2,head_vs_all_pct,tail_vs_all_pct,inverted\n"
                        "liver,1207,0,1207,85,40,60,0,-6.3,0.156,nan,nan,0\n"
                        "liver,1207,500,511,20,8,20,1,-20.5,0.3,nan,nan,0\n"
                        "liver,1207,2000,2007,60,70,90,1,-2.5,0.1,nan,nan,0\n"
                        "raptor,5990,0,5990,5,130,160,0,nan,nan,nan,nan,0\n"
                        "raptor,5990,4000,4012,4,60,90,1,nan,nan,-3.5,1.0,0\n";
  const std::vector<app::ResolutionRow> rows = app::loadResolutionTable(csv);
  ASSERT_EQ(rows.size(), 4u);  // the raptor's own reference row has no error
  EXPECT_EQ(app::nearestRow(rows, "liver", 900)->points, 1207u);   // 900/511 = 1.76 > 1207/900 = 1.34
  EXPECT_EQ(app::nearestRow(rows, "liver", 700)->points, 511u);
  EXPECT_DOUBLE_EQ(app::nearestRow(rows, "liver", 3000)->errorPct, -2.5);
  EXPECT_TRUE(app::nearestRow(rows, "liver", 3000)->againstCalculix);
  const auto raptor = app::nearestRow(rows, "raptor", 2000);  // no C3D10: the head against all vertices
  ASSERT_TRUE(raptor);
  EXPECT_EQ(raptor->points, 4012u);
  EXPECT_DOUBLE_EQ(raptor->errorPct, -3.5);
  EXPECT_FALSE(raptor->againstCalculix);
  EXPECT_FALSE(app::nearestRow(rows, "bunny", 2000));
  EXPECT_TRUE(app::loadResolutionTable(dir.path() / "absent.csv").empty());
}

TEST(ResolutionTable, AMalformedRowNamesFileAndLine) {
  test::TempDir dir;
  const std::filesystem::path csv = dir.path() / "bad.csv";
  std::ofstream(csv) << "header\nliver,1207,0,1207,85,40,60,0,-6.3\nliver,x\n";
  try {
    app::loadResolutionTable(csv);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: "), std::string::npos) << e.what();
  }
}

TEST(ResolutionTable, TheShippedSweepParses) {
  const std::vector<app::ResolutionRow> rows = app::loadResolutionTable(app::dataDir() / "resolution_sweep.csv");
  ASSERT_FALSE(rows.empty()) << "data/resolution_sweep.csv missing or empty";
  EXPECT_TRUE(app::nearestRow(rows, "liver", 1207));
}
