#include "app/options.h"

#include <charconv>
#include <functional>
#include <map>

namespace mfem::app {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw UsageError("meshless-fem: " + what + " (see --help)");
}

int parsePositive(const std::string& option, const std::string& value, int max) {
  int n = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
  if (ec != std::errc() || end != value.data() + value.size() || n < 1 || n > max)
    fail(option + ": expected an integer in [1, " + std::to_string(max) + "], got '" + value + "'");
  return n;
}

void parseSize(Options& o, const std::string& value) {
  const auto x = value.find('x');
  if (x == std::string::npos) fail("--size: expected WxH (e.g. 1280x800), got '" + value + "'");
  o.width = parsePositive("--size", value.substr(0, x), kMaxSize);
  o.height = parsePositive("--size", value.substr(x + 1), kMaxSize);
}

void parseExport(Options& o, const std::string& value) {
  const std::string ext = std::filesystem::path(value).extension().string();
  if (ext != ".tet" && ext != ".vtu") fail("--export: expected a .tet or .vtu file, got '" + value + "'");
  o.exports.emplace_back(value);
}

void parseSimulationExport(Options& o, const std::string& value) {
  const std::string ext = std::filesystem::path(value).extension().string();
  if (ext != ".tet" && ext != ".vtu") fail("--export-simulation: expected a .tet or .vtu file, got '" + value + "'");
  o.simulationExports.emplace_back(value);
}

void parseScreenshot(Options& o, const std::string& value) {
  if (std::filesystem::path(value).extension() != ".png")
    fail("--screenshot: expected a .png file, got '" + value + "'");
  o.screenshot = value;
}

using ValueHandler = std::function<void(Options&, const std::string&)>;

const std::map<std::string, ValueHandler>& valueOptions() {
  static const std::map<std::string, ValueHandler> table = {
      {"--scene", [](Options& o, const std::string& v) {
         if (o.file) fail("two input files: '" + o.file->string() + "' and '" + v + "'");
         o.file = v;
       }},
      {"--frames", [](Options& o, const std::string& v) { o.frames = parsePositive("--frames", v, 1 << 30); }},
      {"--max-substeps", [](Options& o, const std::string& v) { o.maxSubsteps = parsePositive("--max-substeps", v, 1 << 30); }},
      {"--backend", [](Options& o, const std::string& v) {
         if (v == "gpu") o.backend = Backend::Gpu;
         else if (v == "cpu") o.backend = Backend::Cpu;
         else fail("--backend: expected gpu or cpu, got '" + v + "'");
       }},
      {"--set", [](Options& o, const std::string& v) {
         if (v.find('=') == std::string::npos) fail("--set: expected key=value, got '" + v + "'");
         o.overrides.push_back(v);
       }},
      {"--export", parseExport},
      {"--export-simulation", parseSimulationExport},
      {"--render", [](Options& o, const std::string& v) {
         const auto mode = parseRenderMode(v);
         if (!mode) fail("--render: expected volume, volume+surface, surface, wireframe or points, got '" + v + "'");
         o.render = *mode;
       }},
      {"--size", parseSize},
      {"--screenshot", parseScreenshot},
      {"--vsync", [](Options& o, const std::string& v) {
         if (v != "on" && v != "off") fail("--vsync: expected on or off, got '" + v + "'");
         o.vsync = v == "on";
       }},
      {"--shader-dir", [](Options& o, const std::string& v) { o.shaderDir = v; }},
      {"--data-dir", [](Options& o, const std::string& v) { o.dataDir = v; }},
  };
  return table;
}

}  // namespace

Options parseOptions(int argc, const char* const* argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i], value;
    const bool isOption = arg.size() > 1 && arg[0] == '-';
    if (const auto eq = arg.find('='); isOption && eq != std::string::npos && arg.rfind("--set", 0) != 0) {
      value = arg.substr(eq + 1);  // --frames=10 form (but --set=a=b keeps its own '=')
      arg.resize(eq);
    } else if (arg.rfind("--set=", 0) == 0) {
      value = arg.substr(6);
      arg = "--set";
    }
    if (arg == "--help" || arg == "-h") {
      o.help = true;
    } else if (arg == "--headless") {
      o.headless = true;
    } else if (const auto it = valueOptions().find(arg); it != valueOptions().end()) {
      if (value.empty()) {
        if (i + 1 >= argc) fail(arg + ": missing value");
        value = argv[++i];
      }
      it->second(o, value);
    } else if (isOption) {
      fail("unknown option '" + arg + "'");
    } else {
      valueOptions().at("--scene")(o, arg);
    }
  }
  return o;
}

std::string usageText() {
  return R"(usage: meshless-fem [FILE|SCENE] [options]

Opens a scene (.json) or a mesh file (.tet .off .node/.ele .msh .vtk .vtu .mesh, or a surface
.obj .stl .ply tetrahedralised with TetGen) with default settings. Default: data/scenes/liver.json.

  --scene FILE          scene or mesh to open (same as the positional FILE)
  --headless            no window: run --frames frames through an EGL context, print a summary
                        line per simulated second (with --backend cpu no GL is needed at all
                        unless --screenshot is given)
  --frames N            frames to run (headless default 120; windowed: close after N frames)
  --max-substeps N      run at most N substeps per frame; when the CFL rule needs more, each frame
                        runs N substeps of the stable length (slow motion, never unstable).
                        Headless default: no cap (the exact automatic count); windowed default
                        500, also set in the Simulation panel
  --backend gpu|cpu     transform-feedback GPU solver (default) or the double-precision CPU one
  --set key=value       override a scene key, repeatable: --set material.E=2e5 --set kernel=spiky
  --export OUT.tet|OUT.vtu
                        write the final state (repeatable); .vtu holds positions, displacement,
                        strain energy density, von Mises stress and det F per point
  --export-simulation OUT.tet|OUT.vtu
                        the same of the simulation points and their tets when the scene simulates
                        points of its own (simulation.points / simulation.mesh); else as --export
  --render MODE         volume | volume+surface | surface | wireframe | points (default: the scene's render.mode,
                        else volume)
  --size WxH            window or offscreen image size (default 1280x800)
  --screenshot OUT.png  write the last frame as PNG
  --vsync on|off        swap interval of the window (default on)
  --shader-dir DIR      shaders/ folder (default: $MFEM_SHADER_DIR, else the build's source tree)
  --data-dir DIR        data/ folder (default: $MFEM_DATA_DIR, else the build's source tree)
  --help                this text

Exit status: 0 success; 1 failed run, with the reason printed: bad input, or a headless run whose
state went non-finite (CPU: "non-finite state at frame N") or that the GPU watchdog had to restore
("watchdog restored the state K time(s), first noticed at frame N: cause"); 2 usage error.
)";
}

const char* toString(RenderMode mode) {
  switch (mode) {
    case RenderMode::Volume: return "volume";
    case RenderMode::Surface: return "surface";
    case RenderMode::Wireframe: return "wireframe";
    case RenderMode::Points: return "points";
    case RenderMode::VolumeSurface: return "volume+surface";
  }
  return "?";
}

const char* toString(Backend backend) { return backend == Backend::Gpu ? "gpu" : "cpu"; }

std::optional<RenderMode> parseRenderMode(const std::string& text) {
  for (RenderMode m : {RenderMode::Volume, RenderMode::Surface, RenderMode::Wireframe, RenderMode::Points,
                       RenderMode::VolumeSurface})
    if (text == toString(m)) return m;
  return std::nullopt;
}

}  // namespace mfem::app
