#include "sim/scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace mfem::sim;

namespace {

std::string errorOf(const std::string& json) {
  try {
    parseScene(json, "beam.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(Scene, MissingKeysTakeDefaults) {
  const Scene s = parseScene(R"({"mesh": "../beam.tet"})", "beam.json", "/data/scenes");
  const Settings d;
  EXPECT_EQ(s.mesh, std::filesystem::path("/data/scenes/../beam.tet"));
  EXPECT_EQ(s.settings.material.E, d.material.E);
  EXPECT_EQ(s.settings.material.nu, 0.45);
  EXPECT_EQ(s.settings.kernel, Kernel::Normal);
  EXPECT_EQ(s.settings.integration, Integration::Nodal);
  EXPECT_EQ(s.settings.substeps, 0);
  EXPECT_EQ(s.settings.gravity, glm::dvec3(0, -9.81, 0));
  EXPECT_FALSE(s.settings.floor.has_value());
  EXPECT_FALSE(s.settings.sphere.has_value());
  EXPECT_FALSE(s.settings.drag);
}

TEST(Scene, ParsesEveryKey) {
  const Scene s = parseScene(R"({"mesh": "m.tet", "material": {"E": 2e6, "nu": 0.3, "density": 900,
    "damping": 0.5, "kv": 100}, "kernel": "blobby", "support": 1.5, "integration": "consistent", "dt": 0.01, "substeps": 12,
    "gravity": [0, 0, -1], "fixed": [{"min": [0, 0, 0], "max": [1, 1, 1]}], "fixedIndices": [3, 4],
    "floor": {"y": -0.5, "friction": 0.2}, "sphere": {"center": [1, 2, 3], "radius": 0.4},
    "drag": true, "dragStiffness": 100, "cfl": 0.25})", "x.json");
  const Settings& t = s.settings;
  EXPECT_EQ(t.material.E, 2e6);
  EXPECT_EQ(t.material.kv, 100);
  EXPECT_EQ(t.kernel, Kernel::Blobby);
  EXPECT_EQ(t.integration, Integration::Consistent);
  EXPECT_EQ(t.substeps, 12);
  ASSERT_EQ(t.fixed.size(), 1u);
  EXPECT_EQ(t.fixed[0].max, glm::dvec3(1));
  EXPECT_EQ(t.fixedIndices, (std::vector<std::uint32_t>{3, 4}));
  ASSERT_TRUE(t.floor && t.sphere);
  EXPECT_EQ(t.floor->friction, 0.2);
  EXPECT_EQ(t.sphere->center, glm::dvec3(1, 2, 3));
  EXPECT_TRUE(t.drag);
  EXPECT_EQ(t.cflSafety, 0.25);
}

TEST(Scene, ErrorsNameFileAndKeyPath) {
  EXPECT_EQ(errorOf(R"({"mesh": "b.tet", "material": {"nu": 0.7}})"),
            "beam.json: material.nu: must be in [0, 0.5), got 0.7");
  EXPECT_EQ(errorOf(R"({"mesh": "b.tet", "materal": {}})"), "beam.json: materal: unknown key");
  EXPECT_EQ(errorOf(R"({"mesh": "b.tet", "material": {"Young": 1}})"), "beam.json: material.Young: unknown key");
  EXPECT_EQ(errorOf(R"({"mesh": "b.tet", "material": {"E": 0}})"), "beam.json: material.E: must be > 0, got 0");
  EXPECT_EQ(errorOf(R"({"mesh": "b.tet", "dt": -1})"), "beam.json: dt: must be > 0, got -1");
  EXPECT_EQ(errorOf(R"({"mesh": "b.tet", "dt": "fast"})"), "beam.json: dt: expected a number, got \"fast\"");
  EXPECT_EQ(errorOf(R"({"mesh": "b.tet", "gravity": [0, 1]})"), "beam.json: gravity: expected [x, y, z], got [0,1]");
  EXPECT_EQ(errorOf(R"({"mesh": "b.tet", "fixed": [{"min": [0,0,0], "max": [1,"a",1]}]})"),
            "beam.json: fixed[0].max[1]: expected a number, got \"a\"");
  EXPECT_EQ(errorOf(R"({"mesh": "b.tet", "substeps": 0})"),
            "beam.json: substeps: expected \"auto\" or an integer in [1, 1e6], got 0");
  EXPECT_EQ(errorOf(R"({"mesh": "b.tet", "kernel": "gauss"})"),
            "beam.json: kernel: expected \"normal\", \"spiky\" or \"blobby\", got \"gauss\"");
  EXPECT_EQ(errorOf(R"({"mesh": "b.tet", "integration": "exact"})"),
            "beam.json: integration: expected \"nodal\" or \"consistent\", got \"exact\"");
  EXPECT_EQ(errorOf(R"({"mesh": "b.tet", "substepRule": "fast"})"),
            "beam.json: substepRule: expected \"spectral\" or \"geometric\", got \"fast\"");
  EXPECT_EQ(errorOf(R"({"mesh": "b.tet", "spectralSafety": 1.5})"),
            "beam.json: spectralSafety: must be <= 1 (a fraction of the stability limit), got 1.5");
  EXPECT_NE(errorOf(R"({"mesh": "b.tet", "material": {"stabilization": -0.1}})").find("beam.json: material.stabilization:"),
            std::string::npos);
  EXPECT_EQ(errorOf(R"({"material": {}})"), "beam.json: mesh: required: the mesh file, relative to the scene file");
  EXPECT_NE(errorOf(R"({"mesh": )").find("beam.json: invalid JSON"), std::string::npos);
}

TEST(Scene, OverridesUseSamePathsAndValidation) {
  Settings s;
  applyOverride(s, "material.E=2e6");
  applyOverride(s, "kernel=spiky");
  applyOverride(s, "substeps=auto");
  applyOverride(s, "gravity=[0,0,0]");
  applyOverride(s, "floor.y=-0.2");
  EXPECT_EQ(s.material.E, 2e6);
  EXPECT_EQ(s.kernel, Kernel::Spiky);
  EXPECT_EQ(s.gravity, glm::dvec3(0));
  ASSERT_TRUE(s.floor);
  EXPECT_EQ(s.floor->y, -0.2);
  EXPECT_EQ(s.floor->friction, Floor{}.friction);
  try {
    applyOverride(s, "material.nu=0.7");
    FAIL() << "nu = 0.7 accepted";
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "--set: material.nu: must be in [0, 0.5), got 0.7");
  }
  EXPECT_EQ(s.material.nu, Material{}.nu);  // a rejected override changes nothing
  EXPECT_THROW(applyOverride(s, "mesh=x.tet"), SceneError);
  EXPECT_THROW(applyOverride(s, "noequals"), SceneError);
  applyOverride(s, "floor=null");
  EXPECT_FALSE(s.floor);
}

TEST(Scene, MaterialModelKeyFileAndOverride) {
  EXPECT_EQ(parseScene(R"({"mesh": "m.tet"})", "x.json").settings.material.model, MaterialModel::StVK);
  EXPECT_EQ(parseScene(R"({"mesh": "m.tet", "material": {"model": "neohookean"}})", "x.json").settings.material.model,
            MaterialModel::NeoHookean);
  EXPECT_EQ(errorOf(R"({"mesh": "b.tet", "material": {"model": "mooney"}})"),
            "beam.json: material.model: expected \"stvk\", \"neohookean\" or \"corotated\", got \"mooney\"");
  Settings s;
  applyOverride(s, "material.model=corotated");
  EXPECT_EQ(s.material.model, MaterialModel::Corotated);
  applyOverride(s, "material.model=stvk");
  EXPECT_EQ(s.material.model, MaterialModel::StVK);
  EXPECT_THROW(applyOverride(s, "material.model=3"), SceneError);
  EXPECT_EQ(s.material.model, MaterialModel::StVK);  // a rejected override changes nothing
}

TEST(Scene, SaveRoundTripsAndRefusesOverwrite) {
  const auto dir = std::filesystem::temp_directory_path() / "mfem_scene_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "saved.json";
  std::filesystem::remove(file);
  Scene scene = parseScene(R"({"mesh": "m.tet", "kernel": "spiky", "integration": "consistent", "substeps": 7, "substepRule": "geometric",
    "spectralSafety": 0.5, "material": {"stabilization": 0.7, "model": "corotated"}, "sphere": {"center": [1, 2, 3], "radius": 0.4},
    "fixedIndices": [1]})", "in.json", dir);
  saveScene(file, scene);
  EXPECT_THROW(saveScene(file, scene), SceneError);
  EXPECT_NO_THROW(saveScene(file, scene, true));
  const Scene back = loadScene(file);
  EXPECT_EQ(std::filesystem::weakly_canonical(back.mesh), std::filesystem::weakly_canonical(dir / "m.tet"));
  EXPECT_EQ(back.settings.kernel, Kernel::Spiky);
  EXPECT_EQ(back.settings.integration, Integration::Consistent);
  EXPECT_EQ(back.settings.substeps, 7);
  EXPECT_EQ(back.settings.substepRule, SubstepRule::Geometric);
  EXPECT_EQ(back.settings.spectralSafety, 0.5);
  EXPECT_EQ(back.settings.material.stabilization, 0.7);
  EXPECT_EQ(back.settings.material.model, MaterialModel::Corotated);
  ASSERT_TRUE(back.settings.sphere);
  EXPECT_EQ(back.settings.sphere->radius, 0.4);
  EXPECT_EQ(back.settings.fixedIndices, std::vector<std::uint32_t>{1});
  std::filesystem::remove_all(dir);
}

TEST(Scene, ShippedScenesParse) {
  const auto dir = std::filesystem::path(MFEM_DATA_DIR) / "scenes";
  for (const char* name : {"beam.json", "liver.json", "spx-drop.json"}) {
    SCOPED_TRACE(name);
    const Scene s = loadScene(dir / name);
    EXPECT_GT(s.settings.material.E, 0.0);
  }
  EXPECT_TRUE(loadScene(dir / "liver.json").settings.drag);
  EXPECT_TRUE(loadScene(dir / "spx-drop.json").settings.floor.has_value());
  EXPECT_EQ(std::filesystem::weakly_canonical(loadScene(dir / "spx-drop.json").mesh),
            std::filesystem::weakly_canonical(std::filesystem::path(MFEM_DATA_DIR) / "../../shared/data/spx/spx.vtk"));
}

// The render object: defaults, every key, errors with file and key path, --set render.*, save.
TEST(Scene, RenderObjectKeysErrorsOverridesAndSave) {
  const ViewDefaults defaults = parseScene(R"({"mesh": "m.tet"})", "x.json").view;
  EXPECT_EQ(defaults, ViewDefaults{});
  Scene s = parseScene(R"({"mesh": "m.tet", "render": {"mode": "volume+surface", "scalar": "vonMises",
    "transfer": "stress", "opticalDepth": 2.5, "background": [0.1, 0.2, 0.3], "lighting": false}})", "x.json");
  EXPECT_EQ(s.view.mode, "volume+surface");
  EXPECT_EQ(s.view.scalar, "vonMises");
  EXPECT_EQ(s.view.transfer, "stress");
  EXPECT_EQ(s.view.opticalDepth, 2.5);
  EXPECT_EQ(s.view.background, glm::dvec3(0.1, 0.2, 0.3));
  EXPECT_FALSE(s.view.lighting);
  EXPECT_EQ(errorOf(R"({"mesh": "m.tet", "render": {"scalar": "pressure"}})"), "beam.json: render.scalar: expected auto | dataset | distance | strainEnergy | vonMises, got \"pressure\"");
  EXPECT_EQ(errorOf(R"({"mesh": "m.tet", "render": {"opticalDepth": 0}})"), "beam.json: render.opticalDepth: must be > 0, got 0");
  EXPECT_EQ(errorOf(R"({"mesh": "m.tet", "render": {"background": [0, 2, 0]}})"), "beam.json: render.background[1]: must be in [0, 1], got 2");
  EXPECT_EQ(errorOf(R"({"mesh": "m.tet", "render": {"glow": 1}})"), "beam.json: render.glow: unknown key");
  applyOverride(s, "render.lighting=true");
  applyOverride(s, "render.mode=surface");
  applyOverride(s, "material.E=5e5");  // not a render key: the settings
  EXPECT_TRUE(s.view.lighting);
  EXPECT_EQ(s.view.mode, "surface");
  EXPECT_EQ(s.settings.material.E, 5e5);
  EXPECT_THROW(applyOverride(s, "render.mode=hologram"), SceneError);
  EXPECT_EQ(s.view.mode, "surface");  // a rejected override changes nothing
  const auto dir = std::filesystem::temp_directory_path() / "mfem_scene_render_test";
  std::filesystem::create_directories(dir);
  saveScene(dir / "r.json", s, true);
  EXPECT_EQ(loadScene(dir / "r.json").view, s.view);
  std::filesystem::remove_all(dir);
}

TEST(Scene, RenderTransferPointsParseCheckAndRoundTrip) {
  Scene s = parseScene(R"({"mesh": "m.tet", "render": {"transferPoints": [[0, 1, 0, 0, 0.5], [1, 0, 0, 1, 1]]}})", "x.json");
  ASSERT_EQ(s.view.transferPoints.size(), 2u);
  EXPECT_EQ(s.view.transferPoints[1][3], 1.0);
  EXPECT_EQ(errorOf(R"({"mesh": "m.tet", "render": {"transferPoints": [[0, 1, 0, 0]]}})"),
            "beam.json: render.transferPoints[0]: expected [s, r, g, b, a], got [0,1,0,0]");
  EXPECT_EQ(errorOf(R"({"mesh": "m.tet", "render": {"transferPoints": [[0, 1, 0, 0, 1.5]]}})"),
            "beam.json: render.transferPoints[0][4]: must be in [0, 1], got 1.5");
  const auto dir = std::filesystem::temp_directory_path() / "mfem_scene_tf_test";
  std::filesystem::create_directories(dir);
  saveScene(dir / "t.json", s, true);
  EXPECT_EQ(loadScene(dir / "t.json").view, s.view);
  std::filesystem::remove_all(dir);
}

// The simulation object: points or a mesh (resolved like the top-level mesh), never both.
TEST(Scene, SimulationObjectParsesAndChecks) {
  EXPECT_TRUE(parseScene(R"({"mesh": "m.tet"})", "x.json").simulation.empty());
  const Scene p = parseScene(R"({"mesh": "m.tet", "simulation": {"points": 2000}})", "x.json", "/data/scenes");
  EXPECT_EQ(p.simulation.points, 2000u);
  EXPECT_TRUE(p.simulation.mesh.empty());
  const Scene m = parseScene(R"({"mesh": "m.tet", "simulation": {"mesh": "../coarse.tet"}})", "x.json", "/data/scenes");
  EXPECT_EQ(m.simulation.points, 0u);
  EXPECT_EQ(m.simulation.mesh, std::filesystem::path("/data/scenes/../coarse.tet"));
  EXPECT_TRUE(parseScene(R"({"mesh": "m.tet", "simulation": {"mesh": ""}})", "x.json", "/d").simulation.empty());
  EXPECT_TRUE(parseScene(R"({"mesh": "m.tet", "simulation": {"mesh": null, "points": 0}})", "x.json").simulation.empty());
  EXPECT_EQ(errorOf(R"({"mesh": "m.tet", "simulation": {"points": 2000, "mesh": "c.tet"}})"),
            "beam.json: simulation: give points or mesh, not both");
  EXPECT_EQ(errorOf(R"({"mesh": "m.tet", "simulation": {"points": 2.5}})"),
            "beam.json: simulation.points: expected an integer >= 0, got 2.5");
  EXPECT_EQ(errorOf(R"({"mesh": "m.tet", "simulation": {"points": -1}})"),
            "beam.json: simulation.points: expected an integer >= 0, got -1");
  EXPECT_EQ(errorOf(R"({"mesh": "m.tet", "simulation": {"points": "many"}})"),
            "beam.json: simulation.points: expected an integer >= 0, got \"many\"");
  EXPECT_EQ(errorOf(R"({"mesh": "m.tet", "simulation": {"points": 3000000}})"),
            "beam.json: simulation.points: must be <= 2000000, got 3000000");
  EXPECT_EQ(errorOf(R"({"mesh": "m.tet", "simulation": {"mesh": 3}})"),
            "beam.json: simulation.mesh: expected a mesh file name or null, got 3");
  EXPECT_EQ(errorOf(R"({"mesh": "m.tet", "simulation": {"count": 3}})"), "beam.json: simulation.count: unknown key");
  EXPECT_EQ(errorOf(R"({"mesh": "m.tet", "simulation": 3})"), "beam.json: simulation: expected an object, got 3");
}

TEST(Scene, SimulationOverrides) {
  Scene s = parseScene(R"({"mesh": "m.tet"})", "x.json", "/data/scenes");
  applyOverride(s, "simulation.points=2000");
  EXPECT_EQ(s.simulation.points, 2000u);
  const Scene before = s;
  for (const char* bad : {"simulation.points=2.5", "simulation.points=-1", "simulation.points=many",
                          "simulation.count=3", "simulation={\"points\": 5, \"mesh\": \"c.tet\"}", "simulation.points"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(applyOverride(s, bad), SceneError);
    EXPECT_EQ(s.simulation, before.simulation);  // a rejected override changes nothing
    EXPECT_EQ(s.settings.material.E, before.settings.material.E);
  }
  try {
    applyOverride(s, "simulation.points=2.5");
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "--set: simulation.points: expected an integer >= 0, got 2.5");
  }
  applyOverride(s, "simulation.mesh=coarse.tet");  // the working directory's, not the file's folder
  EXPECT_EQ(s.simulation.mesh, std::filesystem::path("coarse.tet"));
  EXPECT_EQ(s.simulation.points, 0u);  // a mesh replaces the points
  applyOverride(s, "simulation={\"points\": 500}");
  EXPECT_EQ(s.simulation, (SimulationPoints{500, {}}));
  applyOverride(s, "simulation=null");
  EXPECT_TRUE(s.simulation.empty());
  Settings settings;  // the settings alone have no simulation object
  EXPECT_THROW(applyOverride(settings, "simulation.points=2000"), SceneError);
}

TEST(Scene, SimulationSaveRoundTrips) {
  const auto dir = std::filesystem::temp_directory_path() / "mfem_scene_sim_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "s.json";
  const auto textOf = [&] {
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  Scene none = parseScene(R"({"mesh": "m.tet"})", "in.json", dir);
  saveScene(file, none, true);
  EXPECT_EQ(textOf().find("simulation"), std::string::npos);  // files without it stay without it
  EXPECT_TRUE(loadScene(file).simulation.empty());
  Scene points = parseScene(R"({"mesh": "m.tet", "simulation": {"points": 1500}})", "in.json", dir);
  saveScene(file, points, true);
  EXPECT_EQ(loadScene(file).simulation, points.simulation);
  Scene mesh = parseScene(R"({"mesh": "m.tet", "simulation": {"mesh": "sub/coarse.tet"}})", "in.json", dir);
  saveScene(file, mesh, true);
  EXPECT_NE(textOf().find("\"sub/coarse.tet\""), std::string::npos);  // relative to the file's folder
  EXPECT_EQ(std::filesystem::weakly_canonical(loadScene(file).simulation.mesh),
            std::filesystem::weakly_canonical(dir / "sub/coarse.tet"));
  mesh.simulation.points = 10;  // both: not a scene saveScene can write
  EXPECT_THROW(saveScene(file, mesh, true), SceneError);
  std::filesystem::remove_all(dir);
}
