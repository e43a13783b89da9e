#pragma once
// The patient's scans as the menus reach them: the catalogue of the --scans
// folder behind interaction::ScanNavigator, opening entries on the scan view.
//
// In the background mode (the live viewer) an entry is read on a worker
// thread, so the video never waits for a DICOM series: open() answers at once
// with the entry's description, and poll(), called once per frame on the UI
// thread, shows the entry when its reading is done (or reports why it could
// not be read). A newer open() or close() supersedes a reading in flight.
// Otherwise (lock-step runs) open() reads on the caller's thread, so a run is
// deterministic frame by frame.
#include <cstdint>
#include <functional>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "app/interaction/scan_navigator.hpp"
#include "app/scanview/scan_view.hpp"
#include "scans/catalogue.hpp"

namespace ts::viewer {

class ScanLibrary final : public interaction::ScanNavigator {
 public:
  // `changed` is called whenever the scan view's content changes (it must be redrawn).
  ScanLibrary(scanview::ScanView& view, std::function<void()> changed)
      : view_(view), changed_(std::move(changed)) {}
  void setCatalogue(scans::Catalogue catalogue) { catalogue_ = std::move(catalogue); }
  [[nodiscard]] const std::optional<scans::Catalogue>& catalogue() const { return catalogue_; }
  void setBackground(bool background) { background_ = background; }

  [[nodiscard]] std::size_t count(const std::string& category) const override;
  Result<std::string> open(const std::string& category, std::size_t index) override;
  void close() override;

  // Background mode: shows the current entry once it has been read; returns
  // "<file>: <reason>" for a current entry that could not be read (the scan
  // view then shows nothing). Readings superseded meanwhile are dropped.
  std::vector<std::string> poll();
  // True while the current entry is being read.
  [[nodiscard]] bool reading() const;

 private:
  struct Reading {
    std::uint64_t request;
    std::future<Result<scanview::ScanContent>> content;
  };
  [[nodiscard]] std::vector<const scans::CatalogueSeries*> entries(const std::string& category) const;
  scanview::ScanView& view_;
  std::function<void()> changed_;
  std::optional<scans::Catalogue> catalogue_;
  bool background_ = false;
  std::uint64_t request_ = 0;  // the current open/close; readings of older ones are dropped
  std::vector<Reading> readings_;
};

// The menu's category names ("MRI", "CT", "X-Ray") as catalogue categories.
std::optional<scans::Category> categoryFromMenuName(const std::string& name);

}  // namespace ts::viewer
