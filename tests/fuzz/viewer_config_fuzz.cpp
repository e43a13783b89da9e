// toolsight.toml, the viewer's configuration (docs/VIEWER.md): toml++'s
// parser, then every table's keys. A configuration that parses prints
// (--print-config) a TOML that parses again to the same print.
#include "app/viewer/viewer_config.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ts::viewer::ViewerConfig config;
  const auto read = ts::viewer::parseViewerConfig(ts::fuzz::asText(data, size), "toolsight.toml", {}, config);
  if (!read) {
    ts::fuzz::requireOneLine(read.error());
    return 0;
  }
  if (const auto valid = ts::viewer::validate(config); !valid) ts::fuzz::requireOneLine(valid.error());
  const std::string printed = ts::viewer::toToml(config);
  ts::viewer::ViewerConfig again;
  const auto reread = ts::viewer::parseViewerConfig(printed, "printed.toml", {}, again);
  if (!reread)
    std::fprintf(stderr, "the printed configuration does not parse: %s\n", reread.error().message.c_str());
  ts::fuzz::require(static_cast<bool>(reread));
  ts::fuzz::require(ts::viewer::toToml(again) == printed);
  return 0;
}
