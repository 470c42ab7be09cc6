#pragma once
// Transfer function: normalised scalar s in [0, 1] -> (r, g, b, a), a 256-entry RGBA table.
// rgb is the emitted colour (0..1); a is the relative extinction, multiplied by
// RenderSettings::opacityScale (per world unit of length) to give tau per unit length.
// The GPU samples it as a linearly filtered 1D texture with texel centres at s = i / 255, and
// `sample` reproduces exactly that interpolation on the CPU (the tests' reference uses it).
#include <glm/glm.hpp>

#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace mfem::render {

class TransferFunctionError : public std::runtime_error {  // what(): "file:line: reason"
 public:
  using std::runtime_error::runtime_error;
};

struct ControlPoint {
  float s;          // position in [0, 1]
  glm::vec4 rgba;   // colour and relative extinction, each in [0, 1]
};

struct TransferFunction {
  static constexpr int kSize = 256;
  std::array<glm::vec4, kSize> table{};  // entry i at s = i / (kSize - 1)

  glm::vec4 sample(float s) const;  // clamps s to [0, 1], linear between entries

  // Piecewise linear through `points` (any order; clamped at both ends). Throws
  // std::invalid_argument when empty or when a value lies outside [0, 1].
  static TransferFunction fromControlPoints(std::vector<ControlPoint> points);
};

// Presets, each designed for one kind of scalar (app::presetFor picks by the scalar shown):
//   Tissue     distance to the surface (0 on the boundary): a pale pink skin of visible opacity,
//              deeper layers darker red and denser, so silhouette and thickness both read;
//   Rainbow    a dataset's own scalar: blue - cyan - green - yellow - red, never below alpha 0.35
//              so low values still show the body;
//   Grayscale  black to white, alpha = s (the transfer tests' plain ramp);
//   Stress     strain energy or von Mises over [0, max]: translucent pale tissue at no stress,
//              yellow, orange, then opaque red at the maximum.
enum class TransferPreset { Tissue, Rainbow, Grayscale, Stress };
inline constexpr int kTransferPresetCount = 4;
TransferFunction preset(TransferPreset which);
const char* presetName(TransferPreset which);

// HAPT's .tf text format: the count `256`, then 256 lines `r g b a` in [0, 1]. Blank lines and
// `#` comments are ignored. Errors (TransferFunctionError "file:line: reason"): unreadable file,
// count other than 256, missing or non-numeric or out-of-range values, too many or too few rows.
TransferFunction loadTransferFunction(const std::filesystem::path& file);

}  // namespace mfem::render
