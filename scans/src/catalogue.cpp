#include "scans/catalogue.hpp"

#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>

#include <algorithm>
#include <map>
#include <system_error>

#include "gdcm_support.hpp"
#include "preflight.hpp"
#include "scans/scan_image.hpp"

namespace ts::scans {
namespace {

bool newerSeries(const CatalogueSeries* a, const CatalogueSeries* b) {
  if (a->date != b->date) return a->date > b->date;
  if (a->time != b->time) return a->time > b->time;
  return a->seriesNumber < b->seriesNumber;
}

bool isDicomdirName(const std::filesystem::path& p) {
  std::string n = p.filename().string();
  std::transform(n.begin(), n.end(), n.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return n == "DICOMDIR";
}

// Files referenced by a DICOMDIR's directory records.
Result<std::vector<std::filesystem::path>> dicomdirFiles(const std::filesystem::path& dicomdir) {
  detail::quietGdcm();
  auto pre = detail::preflight(dicomdir);
  if (!pre) return makeError(dicomdir.string() + ": " + pre.message());
  gdcm::Reader reader;
  reader.SetFileName(dicomdir.string().c_str());
  if (!reader.Read()) return makeError(dicomdir.string() + ": GDCM could not parse the DICOMDIR");
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  const gdcm::Tag records(0x0004, 0x1220);
  if (!ds.FindDataElement(records))
    return makeError(dicomdir.string() + ": DICOMDIR has no Directory Record Sequence");
  gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds.GetDataElement(records).GetValueAsSQ();
  std::vector<std::filesystem::path> files;
  if (!sq) return files;
  const std::filesystem::path base = dicomdir.parent_path();
  for (gdcm::SequenceOfItems::SizeType i = 1; i <= sq->GetNumberOfItems(); ++i) {
    const std::string id = detail::stringValue(sq->GetItem(i).GetNestedDataSet(), gdcm::Tag(0x0004, 0x1500));
    if (id.empty()) continue;
    std::filesystem::path p = base;
    std::size_t start = 0;
    for (;;) {
      const std::size_t end = id.find('\\', start);
      const std::string part = id.substr(start, end == std::string::npos ? std::string::npos : end - start);
      if (part == ".." || part == ".")
        return makeError(dicomdir.string() + ": Referenced File ID \"" + detail::printable(id) +
                         "\" leaves the folder");
      if (!part.empty()) p /= part;
      if (end == std::string::npos) break;
      start = end + 1;
    }
    files.push_back(p);
  }
  return files;
}

}  // namespace

Category categoryOf(const std::string& m) {
  if (m == "CR" || m == "DX" || m == "RF" || m == "XA" || m == "MG") return Category::XRay;
  if (m == "CT") return Category::Ct;
  if (m == "MR") return Category::Mri;
  return Category::Other;
}

const char* categoryName(Category c) {
  switch (c) {
    case Category::XRay:
      return "X-ray";
    case Category::Ct:
      return "CT";
    case Category::Mri:
      return "MRI";
    case Category::Other:
      return "Other";
  }
  return "Other";
}

std::string reasonWithoutFile(const std::string& message, const std::filesystem::path& file) {
  const std::string prefix = file.string() + ": ";
  if (message.rfind(prefix, 0) == 0) return message.substr(prefix.size());
  return message;
}

std::vector<const CatalogueSeries*> Catalogue::allSeries() const {
  std::vector<const CatalogueSeries*> out;
  for (const auto& st : studies)
    for (const auto& se : st.series) out.push_back(&se);
  std::stable_sort(out.begin(), out.end(), newerSeries);
  return out;
}

std::vector<const CatalogueSeries*> Catalogue::entries(Category category) const {
  std::vector<const CatalogueSeries*> out;
  for (const CatalogueSeries* s : allSeries())
    if (s->category == category) out.push_back(s);
  return out;
}

Result<Catalogue> scanFolder(const std::filesystem::path& path) {
  std::error_code ec;
  Catalogue cat;
  cat.root = path;
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_regular_file(path, ec)) {
    if (isDicomdirName(path)) {
      auto listed = dicomdirFiles(path);
      if (!listed) return makeError(listed.message());
      files = std::move(listed.value());
      cat.fromDicomdir = true;
    } else {
      files.push_back(path);
    }
  } else if (std::filesystem::is_directory(path, ec)) {
    const auto top = path / "DICOMDIR";
    bool listed = false;
    if (std::filesystem::is_regular_file(top, ec)) {
      auto fromDir = dicomdirFiles(top);
      if (fromDir) {
        files = std::move(fromDir.value());
        listed = cat.fromDicomdir = true;
      } else {
        cat.errors.push_back({top, reasonWithoutFile(fromDir.message(), top)});
      }
    }
    if (!listed) {
      std::filesystem::recursive_directory_iterator it(
          path, std::filesystem::directory_options::skip_permission_denied, ec);
      if (ec) return makeError(path.string() + ": cannot list the folder: " + ec.message());
      for (const auto end = std::filesystem::recursive_directory_iterator(); it != end; it.increment(ec)) {
        if (ec) break;
        if (it->is_regular_file(ec) && !isDicomdirName(it->path())) files.push_back(it->path());
      }
    }
  } else {
    return makeError(path.string() + ": no such file or folder");
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());  // a DICOMDIR may list a file twice

  std::map<std::string, CatalogueStudy> studies;
  std::map<std::string, CatalogueSeries> series;
  for (const auto& f : files) {
    auto h = readScanHeader(f);
    if (!h) {
      cat.errors.push_back({f, reasonWithoutFile(h.message(), f)});
      continue;
    }
    if (h->seriesInstanceUid.empty()) {
      cat.errors.push_back({f, "no Series Instance UID"});
      continue;
    }
    auto& st = studies[h->studyInstanceUid];
    if (st.studyInstanceUid.empty() && st.description.empty()) {
      st.studyInstanceUid = h->studyInstanceUid;
      st.description = h->studyDescription;
      st.date = h->studyDate.empty() ? h->bestDate() : h->studyDate;
      st.time = h->studyTime;
    }
    auto& se = series[h->seriesInstanceUid];
    if (se.files.empty()) {
      se.seriesInstanceUid = h->seriesInstanceUid;
      se.studyInstanceUid = h->studyInstanceUid;
      se.modality = h->modality;
      se.category = categoryOf(h->modality);
      se.description = h->seriesDescription.empty() ? h->studyDescription : h->seriesDescription;
      se.date = h->bestDate();
      se.time = h->seriesTime.empty() ? h->studyTime : h->seriesTime;
      se.seriesNumber = h->seriesNumber;
    }
    se.files.push_back(f);
    ++se.imageCount;
    se.frameCount += h->frames;
  }
  for (auto& [uid, se] : series) studies[se.studyInstanceUid].series.push_back(std::move(se));
  for (auto& [uid, st] : studies) {
    std::vector<const CatalogueSeries*> order;
    for (const auto& s : st.series) order.push_back(&s);
    std::stable_sort(order.begin(), order.end(), newerSeries);
    std::vector<CatalogueSeries> sorted;
    for (const auto* s : order) sorted.push_back(*s);
    st.series = std::move(sorted);
    cat.studies.push_back(std::move(st));
  }
  std::stable_sort(cat.studies.begin(), cat.studies.end(),
                   [](const CatalogueStudy& a, const CatalogueStudy& b) {
                     if (a.date != b.date) return a.date > b.date;
                     return a.time > b.time;
                   });
  return cat;
}

}  // namespace ts::scans
