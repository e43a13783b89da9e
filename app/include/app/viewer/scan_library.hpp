#pragma once
// The patient's scans as the menus reach them: the catalogue of the --scans
// folder behind interaction::ScanNavigator, opening entries on the scan view.
#include <functional>
#include <optional>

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

  [[nodiscard]] std::size_t count(const std::string& category) const override;
  Result<std::string> open(const std::string& category, std::size_t index) override;
  void close() override;

 private:
  [[nodiscard]] std::vector<const scans::CatalogueSeries*> entries(const std::string& category) const;
  scanview::ScanView& view_;
  std::function<void()> changed_;
  std::optional<scans::Catalogue> catalogue_;
};

// The menu's category names ("MRI", "CT", "X-Ray") as catalogue categories.
std::optional<scans::Category> categoryFromMenuName(const std::string& name);

}  // namespace ts::viewer
