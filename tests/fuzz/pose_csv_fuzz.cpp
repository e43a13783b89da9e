// truth.csv / track.csv as `toolsight compare` reads them, then the
// comparison of the file with itself, as text and as JSON (--json): a track
// compared with itself has no gross error and no unmatched row.
#include "app/report/track_comparison.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto rows = ts::report::parsePoseCsv(std::string(ts::fuzz::asText(data, size)), "track.csv");
  if (!rows) {
    ts::fuzz::requireOneLine(rows.error());
    return 0;
  }
  const ts::report::Comparison self = ts::report::compareTracks(*rows, *rows);
  ts::fuzz::require(self.unmatchedTrackRows == 0);
  for (const auto& tool : self.tools) ts::fuzz::require(tool.all.gross == 0);
  (void)ts::report::formatComparison(self);
  (void)ts::report::comparisonJson(self).dump(2);
  return 0;
}
