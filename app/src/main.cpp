// toolsight: the one binary; every job is a subcommand (see --help).
#include <iostream>

#include "app/cli.hpp"
#include "app/version.hpp"
#include "engine/context.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ToolSight: augmented-reality viewer for laparoscopic surgery, driven by tracked tools"};
  app.set_version_flag("--version", std::string("toolsight ") + ts::kVersion);
  app.require_subcommand(1);
  ts::cli::Outcome outcome;
  ts::cli::registerAll(app, outcome);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  // With TOOLSIGHT_VALIDATION=1 any Vulkan validation message fails the command (tests rely on it).
  if (ts::gfx::totalValidationMessages() > 0) {
    std::cerr << "error: " << ts::gfx::totalValidationMessages() << " Vulkan validation message(s), see above\n";
    return outcome.status == 0 ? 3 : outcome.status;
  }
  return outcome.status;
}
