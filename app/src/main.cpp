// toolsight: the one binary; every job is a subcommand (see --help).
#include <cstdlib>
#include <iostream>
#include <opencv2/core/utils/logger.hpp>

#include "app/cli.hpp"
#include "app/version.hpp"
#include "core/process_memory.hpp"
#include "engine/context.hpp"

namespace {

// OpenCV, its FFmpeg and GStreamer backends print their own lines on a bad file
// or a missing camera; ToolSight reports the failure itself, as one line.
void silenceLibraryLogs() {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);  // AV_LOG_QUIET, read when the FFmpeg backend loads
  setenv("OPENCV_VIDEOIO_DEBUG", "0", 0);
}

}  // namespace

int main(int argc, char** argv) {
  ts::configureHeap();
  silenceLibraryLogs();
  CLI::App app{"ToolSight: augmented-reality viewer for laparoscopic surgery, driven by tracked tools"};
  app.set_version_flag("--version", std::string("toolsight ") + ts::kVersion);
  app.require_subcommand(1);
  ts::cli::Outcome outcome;
  ts::cli::registerAll(app, outcome);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // One line, like every other failure; a first word that is no subcommand is named.
    std::string message = e.what();
    if (argc > 1 && argv[1][0] != '-') {
      try {
        (void)app.get_subcommand(argv[1]);
      } catch (const CLI::OptionNotFound&) {
        message = std::string(argv[1]) + ": unknown subcommand (toolsight --help lists them)";
      }
    }
    std::cerr << "error: " << message << '\n';
    return 2;
  }
  // With TOOLSIGHT_VALIDATION=1 any Vulkan validation message fails the command (tests rely on it).
  if (ts::gfx::totalValidationMessages() > 0) {
    std::cerr << "error: " << ts::gfx::totalValidationMessages()
              << " Vulkan validation message(s), see above\n";
    return outcome.status == 0 ? 3 : outcome.status;
  }
  return outcome.status;
}
