// The session log, events.jsonl (docs/EVENTS.md), as `toolsight report
// session` reads it: one JSON object per line, then the trial tables.
#include "app/report/session_report.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto trials = ts::report::parseSessionEvents(ts::fuzz::asText(data, size), "events.jsonl");
  if (!trials) {
    ts::fuzz::requireOneLine(trials.error());
    return 0;
  }
  (void)ts::report::formatSessionReport(*trials);
  return 0;
}
