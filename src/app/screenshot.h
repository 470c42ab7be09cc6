#pragma once
// Screenshots as PNG (render::writePng). Both are READBACKS: only on an explicit request (the
// P/F12 key, the button, --screenshot at exit), never as part of the regular frame.
#include "render/offscreen.h"

#include <filesystem>

namespace mfem::app {

// The window's default framebuffer (scene and panels), size in pixels.
void saveWindowScreenshot(const std::filesystem::path& file, glm::ivec2 size);
// An offscreen target (headless runs).
void saveOffscreenScreenshot(const std::filesystem::path& file, const render::OffscreenTarget& target);

}  // namespace mfem::app
