// meshless-fem: parse args -> context -> load scene -> frame loop -> RAII teardown.
#include "app/headless.h"
#include "app/open_input.h"
#include "app/options.h"
#include "app/paths.h"
#include "gl/shader.h"

#include <iostream>

using namespace mfem;

int main(int argc, char** argv) {
  app::Options options;
  try {
    options = app::parseOptions(argc, argv);
  } catch (const app::UsageError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
  if (options.help) {
    std::cout << app::usageText();
    return 0;
  }
  try {
    if (options.dataDir) app::setDataDir(*options.dataDir);
    if (options.shaderDir) gl::setShaderDir(*options.shaderDir);
    const app::Input input = app::openInput(options.file.value_or(app::defaultScene()), options.overrides);
    app::runHeadless(options, input, std::cout);
  } catch (const std::exception& e) {
    std::cerr << "meshless-fem: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
