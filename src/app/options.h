#pragma once
// Command line of `meshless-fem [FILE|SCENE] [options]` (see usageText() for the reference).
// parseOptions never exits: bad input throws UsageError (main prints it and exits 2), `--help`
// sets Options::help.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mfem::app {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Backend { Gpu, Cpu };
enum class RenderMode { Volume, Surface, Wireframe, Points, VolumeSurface };

struct Options {
  std::optional<std::filesystem::path> file;   // scene (.json) or mesh; empty: the default scene
  bool headless = false;
  std::optional<int> frames;                   // headless default kDefaultHeadlessFrames; windowed: until closed
  // Cap on substeps per frame (slow motion above it, see sim::planSubsteps). Headless: none unless
  // given; windowed: the viewer's initial cap (default kViewerMaxSubsteps in viewer_state.h).
  std::optional<int> maxSubsteps;
  Backend backend = Backend::Gpu;
  std::vector<std::string> overrides;          // "key.path=value", applied in order (sim/scene.h)
  std::vector<std::filesystem::path> exports;  // .tet and/or .vtu files written with the final state
  std::vector<std::filesystem::path> simulationExports;  // the same of the simulation points (scene key simulation)
  std::optional<RenderMode> render;  // --render; absent: the scene's render.mode
  int width = 1280, height = 800;              // window or offscreen size, pixels
  std::optional<std::filesystem::path> screenshot;  // PNG of the last frame
  bool vsync = true;
  std::optional<std::filesystem::path> shaderDir, dataDir;
  bool help = false;
};

inline constexpr int kDefaultHeadlessFrames = 120;
inline constexpr int kMaxSize = 16384;  // largest accepted --size edge, pixels (GL_MAX_RENDERBUFFER_SIZE class)

// argv[0] is skipped. Throws UsageError "meshless-fem: <what>" for an unknown option, a missing or
// malformed value (--frames 0, --size 10x, --backend vulkan, --export a.obj), or two input files.
Options parseOptions(int argc, const char* const* argv);
std::string usageText();

const char* toString(RenderMode mode);
const char* toString(Backend backend);
// "volume" -> Volume etc.; nullopt for anything else.
std::optional<RenderMode> parseRenderMode(const std::string& text);

}  // namespace mfem::app
