#include "app/viewer/scan_library.hpp"

#include <chrono>

namespace ts::viewer {

std::optional<scans::Category> categoryFromMenuName(const std::string& name) {
  if (name == "CT") return scans::Category::Ct;
  if (name == "MRI" || name == "MR") return scans::Category::Mri;
  if (name == "X-Ray" || name == "X-ray" || name == "XRay") return scans::Category::XRay;
  return std::nullopt;
}

std::vector<const scans::CatalogueSeries*> ScanLibrary::entries(const std::string& category) const {
  const auto c = categoryFromMenuName(category);
  if (!catalogue_ || !c) return {};
  return catalogue_->entries(*c);
}

std::size_t ScanLibrary::count(const std::string& category) const { return entries(category).size(); }

Result<std::string> ScanLibrary::open(const std::string& category, std::size_t index) {
  const auto list = entries(category);
  if (index >= list.size()) return makeError(category + ": no entry " + std::to_string(index));
  const scans::CatalogueSeries& s = *list[index];
  const std::string description = s.description.empty() ? s.modality : s.description;
  ++request_;
  if (background_) {
    readings_.push_back(
        {request_, std::async(std::launch::async, [entry = s] { return scanview::readScanContent(entry); })});
    return description;
  }
  auto st = view_.open(s);
  changed_();
  if (!st) return st.error();
  return description;
}

void ScanLibrary::close() {
  ++request_;
  view_.close();
  changed_();
}

std::vector<std::string> ScanLibrary::poll() {
  std::vector<std::string> failures;
  for (auto it = readings_.begin(); it != readings_.end();) {
    if (it->content.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      ++it;
      continue;
    }
    auto content = it->content.get();
    if (it->request == request_) {
      Status st = content ? view_.openContent(std::move(content).value()) : Status(content.error());
      if (!st) {
        view_.close();
        failures.push_back(st.message());
      }
      changed_();
    }
    it = readings_.erase(it);
  }
  return failures;
}

bool ScanLibrary::reading() const {
  for (const Reading& r : readings_)
    if (r.request == request_) return true;
  return false;
}

}  // namespace ts::viewer
