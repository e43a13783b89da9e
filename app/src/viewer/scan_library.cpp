#include "app/viewer/scan_library.hpp"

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
  auto st = view_.open(s);
  changed_();
  if (!st) return st.error();
  return s.description.empty() ? s.modality : s.description;
}

void ScanLibrary::close() {
  view_.close();
  changed_();
}

}  // namespace ts::viewer
