#include "sim/scene.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <sstream>

namespace mfem::sim {
namespace {

using nlohmann::json;

// Where in which file a value sits, for "file: key.path: reason" messages.
struct Where {
  std::string file, path;
  Where operator/(const std::string& key) const { return {file, path.empty() ? key : path + "." + key}; }
  Where operator[](std::size_t i) const { return {file, path + "[" + std::to_string(i) + "]"}; }
  [[noreturn]] void fail(const std::string& why) const { throw SceneError(file + ": " + path + ": " + why); }
};

double number(const json& j, const Where& w) {
  if (!j.is_number()) w.fail("expected a number, got " + j.dump());
  const double v = j.get<double>();
  if (!std::isfinite(v)) w.fail("must be finite");
  return v;
}
double positive(const json& j, const Where& w) {
  const double v = number(j, w);
  if (!(v > 0.0)) w.fail("must be > 0, got " + j.dump());
  return v;
}
double nonNegative(const json& j, const Where& w) {
  const double v = number(j, w);
  if (v < 0.0) w.fail("must be >= 0, got " + j.dump());
  return v;
}
glm::dvec3 vec3(const json& j, const Where& w) {
  if (!j.is_array() || j.size() != 3) w.fail("expected [x, y, z], got " + j.dump());
  return {number(j[0], w[0]), number(j[1], w[1]), number(j[2], w[2])};
}
void object(const json& j, const Where& w) {
  if (!j.is_object()) w.fail("expected an object, got " + j.dump());
}

using Field = std::function<void(Settings&, const json&, const Where&)>;
using Fields = std::map<std::string, Field>;

// Applies every key of object j through the table; keys not in the table are errors.
void applyFields(const Fields& fields, Settings& s, const json& j, const Where& w) {
  object(j, w);
  for (const auto& [key, value] : j.items()) {
    const auto it = fields.find(key);
    if (it == fields.end()) (w / key).fail("unknown key");
    it->second(s, value, w / key);
  }
}

MaterialModel materialModelFrom(const json& j, const Where& w) {
  if (j.is_string())
    if (const std::optional<MaterialModel> m = materialModelFromKey(j.get<std::string>())) return *m;
  w.fail("expected " + materialModelKeys() + ", got " + j.dump());
}

const Fields& materialFields() {
  static const Fields f{
      {"E", [](Settings& s, const json& j, const Where& w) { s.material.E = positive(j, w); }},
      {"nu", [](Settings& s, const json& j, const Where& w) {
         const double v = number(j, w);
         if (!(v >= 0.0 && v < 0.5)) w.fail("must be in [0, 0.5), got " + j.dump());
         s.material.nu = v;
       }},
      {"density", [](Settings& s, const json& j, const Where& w) { s.material.density = positive(j, w); }},
      {"damping", [](Settings& s, const json& j, const Where& w) { s.material.damping = nonNegative(j, w); }},
      {"kv", [](Settings& s, const json& j, const Where& w) { s.material.kv = nonNegative(j, w); }},
      {"stabilization", [](Settings& s, const json& j, const Where& w) { s.material.stabilization = nonNegative(j, w); }},
      {"model", [](Settings& s, const json& j, const Where& w) { s.material.model = materialModelFrom(j, w); }}};
  return f;
}
const Fields& floorFields() {
  static const Fields f{
      {"y", [](Settings& s, const json& j, const Where& w) { s.floor->y = number(j, w); }},
      {"friction", [](Settings& s, const json& j, const Where& w) { s.floor->friction = nonNegative(j, w); }}};
  return f;
}
const Fields& sphereFields() {
  static const Fields f{
      {"center", [](Settings& s, const json& j, const Where& w) { s.sphere->center = vec3(j, w); }},
      {"radius", [](Settings& s, const json& j, const Where& w) { s.sphere->radius = positive(j, w); }}};
  return f;
}

Kernel kernelFrom(const json& j, const Where& w) {
  if (j == "normal") return Kernel::Normal;
  if (j == "spiky") return Kernel::Spiky;
  if (j == "blobby") return Kernel::Blobby;
  w.fail("expected \"normal\", \"spiky\" or \"blobby\", got " + j.dump());
}
Integration integrationFrom(const json& j, const Where& w) {
  if (j == "nodal") return Integration::Nodal;
  if (j == "consistent") return Integration::Consistent;
  w.fail("expected \"nodal\" or \"consistent\", got " + j.dump());
}
SubstepRule substepRuleFrom(const json& j, const Where& w) {
  if (j == "spectral") return SubstepRule::Spectral;
  if (j == "geometric") return SubstepRule::Geometric;
  w.fail("expected \"spectral\" or \"geometric\", got " + j.dump());
}
int substepsFrom(const json& j, const Where& w) {
  if (j == "auto") return 0;
  if (!j.is_number_integer() || j.get<long long>() < 1 || j.get<long long>() > 1000000)
    w.fail("expected \"auto\" or an integer in [1, 1e6], got " + j.dump());
  return j.get<int>();
}
std::vector<Box> boxesFrom(const json& j, const Where& w) {
  if (!j.is_array()) w.fail("expected a list of {min, max} boxes, got " + j.dump());
  std::vector<Box> boxes;
  for (std::size_t i = 0; i < j.size(); ++i) {
    object(j[i], w[i]);
    for (const auto& [key, v] : j[i].items())
      if (key != "min" && key != "max") (w[i] / key).fail("unknown key");
    if (!j[i].contains("min") || !j[i].contains("max")) w[i].fail("needs both min and max");
    const Box b{vec3(j[i]["min"], w[i] / "min"), vec3(j[i]["max"], w[i] / "max")};
    if (!glm::all(glm::lessThanEqual(b.min, b.max))) w[i].fail("min must be <= max componentwise");
    boxes.push_back(b);
  }
  return boxes;
}
std::vector<std::uint32_t> indicesFrom(const json& j, const Where& w) {
  if (!j.is_array()) w.fail("expected a list of point indices, got " + j.dump());
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number_unsigned() || j[i].get<unsigned long long>() > 0xffffffffull)
      w[i].fail("expected a point index >= 0, got " + j[i].dump());
    out.push_back(j[i].get<std::uint32_t>());
  }
  return out;
}

const Fields& settingsFields() {
  static const Fields f{
      {"material", [](Settings& s, const json& j, const Where& w) { applyFields(materialFields(), s, j, w); }},
      {"kernel", [](Settings& s, const json& j, const Where& w) { s.kernel = kernelFrom(j, w); }},
      {"support", [](Settings& s, const json& j, const Where& w) { s.support = positive(j, w); }},
      {"integration", [](Settings& s, const json& j, const Where& w) { s.integration = integrationFrom(j, w); }},
      {"dt", [](Settings& s, const json& j, const Where& w) { s.dt = positive(j, w); }},
      {"substeps", [](Settings& s, const json& j, const Where& w) { s.substeps = substepsFrom(j, w); }},
      {"gravity", [](Settings& s, const json& j, const Where& w) { s.gravity = vec3(j, w); }},
      {"fixed", [](Settings& s, const json& j, const Where& w) { s.fixed = boxesFrom(j, w); }},
      {"fixedIndices", [](Settings& s, const json& j, const Where& w) { s.fixedIndices = indicesFrom(j, w); }},
      {"floor", [](Settings& s, const json& j, const Where& w) {
         if (j.is_null()) return s.floor.reset();
         if (!s.floor) s.floor.emplace();
         applyFields(floorFields(), s, j, w);
       }},
      {"sphere", [](Settings& s, const json& j, const Where& w) {
         if (j.is_null()) return s.sphere.reset();
         if (!s.sphere) s.sphere.emplace();
         applyFields(sphereFields(), s, j, w);
       }},
      {"drag", [](Settings& s, const json& j, const Where& w) {
         if (!j.is_boolean()) w.fail("expected true or false, got " + j.dump());
         s.drag = j.get<bool>();
       }},
      {"dragStiffness", [](Settings& s, const json& j, const Where& w) { s.dragStiffness = positive(j, w); }},
      {"substepRule", [](Settings& s, const json& j, const Where& w) { s.substepRule = substepRuleFrom(j, w); }},
      {"spectralSafety", [](Settings& s, const json& j, const Where& w) {
         s.spectralSafety = positive(j, w);
         if (s.spectralSafety > 1.0) w.fail("must be <= 1 (a fraction of the stability limit), got " + j.dump());
       }},
      {"cfl", [](Settings& s, const json& j, const Where& w) { s.cflSafety = positive(j, w); }}};
  return f;
}

// One of `names`, else "expected one of ...".
std::string oneOf(const json& j, const Where& w, std::initializer_list<const char*> names) {
  std::string list;
  for (const char* n : names) {
    if (j.is_string() && j.get<std::string>() == n) return n;
    list += (list.empty() ? "" : " | ") + std::string(n);
  }
  w.fail("expected " + list + ", got " + j.dump());
}

ViewDefaults viewFrom(const json& j, const Where& w, ViewDefaults v = {}) {
  object(j, w);
  for (const auto& [key, value] : j.items()) {
    const Where at = w / key;
    if (key == "mode") v.mode = oneOf(value, at, {"volume", "volume+surface", "surface", "wireframe", "points"});
    else if (key == "scalar") v.scalar = oneOf(value, at, {"auto", "dataset", "distance", "strainEnergy", "vonMises"});
    else if (key == "transfer") v.transfer = oneOf(value, at, {"auto", "tissue", "rainbow", "grayscale", "stress"});
    else if (key == "opticalDepth") v.opticalDepth = positive(value, at);
    else if (key == "transferPoints") {
      if (!value.is_array() || value.empty()) at.fail("expected [[s, r, g, b, a], ...], got " + value.dump());
      v.transferPoints.clear();
      for (std::size_t i = 0; i < value.size(); ++i) {
        if (!value[i].is_array() || value[i].size() != 5) at[i].fail("expected [s, r, g, b, a], got " + value[i].dump());
        std::array<double, 5> point{};
        for (std::size_t c = 0; c < 5; ++c) {
          point[c] = number(value[i][c], at[i][c]);
          if (point[c] < 0.0 || point[c] > 1.0) at[i][c].fail("must be in [0, 1], got " + value[i][c].dump());
        }
        v.transferPoints.push_back(point);
      }
    }
    else if (key == "background") {
      v.background = vec3(value, at);
      for (int c = 0; c < 3; ++c)
        if (v.background[c] < 0.0 || v.background[c] > 1.0) at[std::size_t(c)].fail("must be in [0, 1], got " + value[c].dump());
    } else if (key == "shading" || key == "overlayColour") {
      if (!value.is_array() || value.size() != 4) at.fail("expected [4 numbers], got " + value.dump());
      glm::dvec4 q;
      for (int c = 0; c < 4; ++c) {
        q[c] = number(value[std::size_t(c)], at[std::size_t(c)]);
        const double hi = key == "shading" && c == 3 ? 1e4 : 1.0, lo = key == "shading" && c == 3 ? 1.0 : 0.0;
        if (q[c] < lo || q[c] > hi) at[std::size_t(c)].fail("must be in [" + json(lo).dump() + ", " + json(hi).dump() + "], got " + value[std::size_t(c)].dump());
      }
      (key == "shading" ? v.shading : v.overlayColour) = q;
    } else if (key == "autoRange") {
      if (!value.is_boolean()) at.fail("expected true or false, got " + value.dump());
      v.autoRange = value.get<bool>();
    } else if (key == "scalarMax") {
      v.scalarMax = positive(value, at);
    } else if (key == "lighting") {
      if (!value.is_boolean()) at.fail("expected true or false, got " + value.dump());
      v.lighting = value.get<bool>();
    } else {
      at.fail("unknown key");
    }
  }
  return v;
}

// Catches a slip of a zero or two before TetGen is asked for that many points.
constexpr std::size_t kMaxSimulationPoints = 2000000;

// The "simulation" object's keys applied over `s`; a non-empty points or mesh replaces the other,
// and the two together in one object are an error. Relative mesh paths are taken from `baseDir`.
SimulationPoints simulationFrom(const json& j, const Where& w, const std::filesystem::path& baseDir,
                                SimulationPoints s = {}) {
  if (j.is_null()) return {};
  object(j, w);
  std::optional<std::size_t> points;
  std::optional<std::filesystem::path> mesh;
  for (const auto& [key, value] : j.items()) {
    const Where at = w / key;
    if (key == "points") {
      if (!value.is_number_integer() || value < 0) at.fail("expected an integer >= 0, got " + value.dump());
      if (value > kMaxSimulationPoints) at.fail("must be <= " + std::to_string(kMaxSimulationPoints) + ", got " + value.dump());
      points = value.get<std::size_t>();
    } else if (key == "mesh") {
      if (!value.is_null() && !value.is_string()) at.fail("expected a mesh file name or null, got " + value.dump());
      const std::string name = value.is_string() ? value.get<std::string>() : "";
      mesh = name.empty() ? std::filesystem::path{} : baseDir / name;
    } else {
      at.fail("unknown key");
    }
  }
  if (points.value_or(0) > 0 && !mesh.value_or(std::filesystem::path{}).empty())
    w.fail("give points or mesh, not both");
  if (points) {
    s.points = *points;
    if (s.points > 0) s.mesh.clear();
  }
  if (mesh) {
    s.mesh = *mesh;
    if (!s.mesh.empty()) s.points = 0;
  }
  return s;
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& name, const std::filesystem::path& baseDir) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw SceneError(name + ": invalid JSON: " + e.what());
  }
  const Where top{name, ""};
  if (!root.is_object()) throw SceneError(name + ": expected a JSON object at the top level");
  if (!root.contains("mesh") || !root["mesh"].is_string())
    (top / "mesh").fail("required: the mesh file, relative to the scene file");
  Scene scene;
  scene.mesh = baseDir / root["mesh"].get<std::string>();
  root.erase("mesh");
  if (root.contains("render")) {
    scene.view = viewFrom(root["render"], top / "render");
    root.erase("render");
  }
  if (root.contains("simulation")) {
    scene.simulation = simulationFrom(root["simulation"], top / "simulation", baseDir);
    root.erase("simulation");
  }
  applyFields(settingsFields(), scene.settings, root, top);
  return scene;
}

Scene loadScene(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw SceneError(file.string() + ": cannot open scene file");
  std::stringstream text;
  text << in.rdbuf();
  return parseScene(text.str(), file.string(), file.parent_path());
}

namespace {
// An override's value as JSON; a bare word that is not JSON (spiky, auto, volume+surface) is a string.
json overrideValue(const std::string& text) {
  try {
    return json::parse(text);
  } catch (const json::parse_error&) {
    return text;
  }
}
}  // namespace

void applyOverride(Scene& scene, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const std::string key = assignment.substr(0, eq);
  const auto under = [&](const std::string& name) { return key == name || key.rfind(name + ".", 0) == 0; };
  const std::string object = under("render") ? "render" : under("simulation") ? "simulation" : "";
  if (object.empty()) return applyOverride(scene.settings, assignment);
  if (eq == std::string::npos) throw SceneError("--set: " + assignment + ": expected key.path=value");
  const json value = overrideValue(assignment.substr(eq + 1));
  const json patch = key == object ? value : json{{key.substr(object.size() + 1), value}};
  // Both build a new value from a copy, so a rejected override leaves the scene untouched; an
  // override's file names are the user's, relative to the working directory (no baseDir).
  if (object == "render") scene.view = viewFrom(patch, Where{"--set", object}, scene.view);
  else scene.simulation = simulationFrom(patch, Where{"--set", object}, {}, scene.simulation);
}

void applyOverride(Settings& settings, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set: " + assignment + ": expected key.path=value");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  const json value = overrideValue(text);
  // Nest "a.b.c" into {"a": {"b": {"c": value}}} and apply it through the file's own tables, on a
  // copy so a rejected override leaves the settings untouched.
  json patch = value;
  std::string rest = key;
  for (auto dot = rest.rfind('.'); dot != std::string::npos; dot = rest.rfind('.')) {
    patch = json{{rest.substr(dot + 1), patch}};
    rest.erase(dot);
  }
  patch = json{{rest, patch}};
  Settings copy = settings;
  applyFields(settingsFields(), copy, patch, Where{"--set", ""});
  settings = std::move(copy);
}

namespace {

json toJson(const Settings& s) {
  static const char* kernels[] = {"normal", "spiky", "blobby"};
  auto v3 = [](const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); };
  json j;
  j["material"] = {{"E", s.material.E}, {"nu", s.material.nu}, {"density", s.material.density},
                   {"damping", s.material.damping}, {"kv", s.material.kv},
                   {"stabilization", s.material.stabilization},
                   {"model", info(s.material.model).key}};
  j["kernel"] = kernels[static_cast<int>(s.kernel)];
  j["support"] = s.support;
  if (s.integration != Integration::Nodal) j["integration"] = "consistent";
  j["dt"] = s.dt;
  j["substeps"] = s.substeps == 0 ? json("auto") : json(s.substeps);
  j["gravity"] = v3(s.gravity);
  if (!s.fixed.empty()) {
    j["fixed"] = json::array();
    for (const Box& b : s.fixed) j["fixed"].push_back({{"min", v3(b.min)}, {"max", v3(b.max)}});
  }
  if (!s.fixedIndices.empty()) j["fixedIndices"] = s.fixedIndices;
  if (s.floor) j["floor"] = {{"y", s.floor->y}, {"friction", s.floor->friction}};
  if (s.sphere) j["sphere"] = {{"center", v3(s.sphere->center)}, {"radius", s.sphere->radius}};
  j["drag"] = s.drag;
  j["dragStiffness"] = s.dragStiffness;
  j["substepRule"] = s.substepRule == SubstepRule::Spectral ? "spectral" : "geometric";
  j["spectralSafety"] = s.spectralSafety;
  j["cfl"] = s.cflSafety;
  return j;
}

}  // namespace

void saveScene(const std::filesystem::path& file, const Scene& scene, bool overwrite) {
  if (!overwrite && std::filesystem::exists(file))
    throw SceneError(file.string() + ": exists; refusing to overwrite");
  json j = toJson(scene.settings);
  const ViewDefaults& v = scene.view;
  j["render"] = {{"mode", v.mode}, {"scalar", v.scalar}, {"transfer", v.transfer}, {"opticalDepth", v.opticalDepth},
                 {"background", json::array({v.background.x, v.background.y, v.background.z})},
                 {"lighting", v.lighting},
                 {"shading", json::array({v.shading.x, v.shading.y, v.shading.z, v.shading.w})},
                 {"autoRange", v.autoRange},
                 {"overlayColour", json::array({v.overlayColour.x, v.overlayColour.y, v.overlayColour.z, v.overlayColour.w})}};
  if (v.scalarMax > 0.0) j["render"]["scalarMax"] = v.scalarMax;
  if (!v.transferPoints.empty()) j["render"]["transferPoints"] = v.transferPoints;
  const auto dir = std::filesystem::absolute(file).parent_path();
  const auto relative = [&](const std::filesystem::path& p) {
    return std::filesystem::absolute(p).lexically_proximate(dir).generic_string();
  };
  j["mesh"] = relative(scene.mesh);
  const SimulationPoints& sim = scene.simulation;
  if (sim.points > 0 && !sim.mesh.empty()) throw SceneError(file.string() + ": simulation: give points or mesh, not both");
  if (sim.points > 0) j["simulation"] = {{"points", sim.points}};
  if (!sim.mesh.empty()) j["simulation"] = {{"mesh", relative(sim.mesh)}};
  std::ofstream out(file);
  if (!out) throw SceneError(file.string() + ": cannot open for writing");
  out << j.dump(2) << "\n";
  if (!out) throw SceneError(file.string() + ": write failed");
}

}  // namespace mfem::sim
