#include "scans/scan_info.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "scans/display.hpp"
#include "scans/series_images.hpp"
#include "scans/series_volume.hpp"

namespace ts::scans {
namespace {

InfoJson vec3(const std::array<double, 3>& v) { return InfoJson::array({v[0], v[1], v[2]}); }

std::string windowSource(const ScanHeader& h) {
  if (h.window) return "file";
  if (h.voiLut) return "voi_lut";
  return "min_max";
}

// Statistics over images that do not form a volume, weighted by their sample counts.
ValueStats pooledStats(const std::vector<ScanImage>& images) {
  ValueStats pooled;
  double sum = 0;
  for (const auto& im : images) {
    const ValueStats s = computeStats(im);
    if (s.count == 0) continue;
    pooled.min = pooled.count == 0 ? s.min : std::min(pooled.min, s.min);
    pooled.max = pooled.count == 0 ? s.max : std::max(pooled.max, s.max);
    sum += s.mean * static_cast<double>(s.count);
    pooled.count += s.count;
  }
  pooled.mean = pooled.count > 0 ? sum / static_cast<double>(pooled.count) : 0.0;
  return pooled;
}

// YYYYMMDD as YYYY-MM-DD; anything else as it is.
std::string prettyDate(const std::string& d) {
  if (d.size() != 8) return d.empty() ? "(no date)" : d;
  return d.substr(0, 4) + "-" + d.substr(4, 2) + "-" + d.substr(6, 2);
}

}  // namespace

InfoJson imageInfo(const ScanImage& im) {
  const ScanHeader& h = im.header;
  const ValueStats s = computeStats(im);
  const Window w = defaultWindow(im);
  InfoJson j;
  j["file"] = h.path.string();
  j["modality"] = h.modality;
  j["rows"] = h.rows;
  j["columns"] = h.columns;
  j["frames"] = h.frames;
  j["photometric"] = h.photometric;
  j["transfer_syntax"] = h.transferSyntaxUid;
  j["transfer_syntax_name"] = h.transferSyntaxName;
  j["samples_per_pixel"] = h.samplesPerPixel;
  j["bits_allocated"] = h.bitsAllocated;
  j["bits_stored"] = h.bitsStored;
  j["signed"] = h.pixelSigned;
  j["rescale"] = InfoJson::array({h.rescaleSlope, h.rescaleIntercept});
  if (h.doseGridScaling) j["dose_grid_scaling"] = *h.doseGridScaling;  // min/max/mean are in Gy
  j["window"] = InfoJson::array({w.centre, w.width});
  j["window_source"] = windowSource(h);
  j["min"] = s.min;
  j["max"] = s.max;
  j["mean"] = s.mean;
  j["sop_instance_uid"] = h.sopInstanceUid;
  j["series_instance_uid"] = h.seriesInstanceUid;
  j["study_instance_uid"] = h.studyInstanceUid;
  j["series_description"] = h.seriesDescription;
  j["date"] = h.bestDate();
  if (h.geometry.hasSpacing) j["pixel_spacing"] = InfoJson::array({h.geometry.spacingX, h.geometry.spacingY});
  if (h.geometry.hasPosition) j["position"] = vec3(h.geometry.position);
  if (h.geometry.hasOrientation)
    j["orientation"] = InfoJson::array({vec3(h.geometry.rowDirection), vec3(h.geometry.columnDirection)});
  if (h.paddingValue) j["pixel_padding_value"] = *h.paddingValue;
  return j;
}

InfoJson seriesInfo(const CatalogueSeries& se, std::vector<LoadError>& errors) {
  InfoJson j;
  j["series_instance_uid"] = se.seriesInstanceUid;
  j["modality"] = se.modality;
  j["category"] = categoryName(se.category);
  j["description"] = se.description;
  j["date"] = se.date;
  j["images"] = se.imageCount;
  SeriesImages r = readSeriesImages(se);
  errors.insert(errors.end(), r.errors.begin(), r.errors.end());
  const std::size_t failed = r.errors.size();
  if (failed == 0 && formsSliceVolume(r.images)) {
    auto v = buildSeriesVolume(std::move(r.images));
    if (v) {
      const ValueStats s = computeStats(*v);
      j["slices"] = v->slices;
      j["size"] = InfoJson::array({v->columns, v->rows, v->slices});
      j["spacing"] = vec3(v->spacing);
      j["origin"] = vec3(v->origin);
      j["orientation"] = InfoJson::array({vec3(v->rowDirection), vec3(v->columnDirection)});
      j["min"] = s.min;
      j["max"] = s.max;
      j["mean"] = s.mean;
      j["warnings"] = v->warnings;
      return j;
    }
    j["volume_error"] = v.message();
    return j;
  }
  const ValueStats s = pooledStats(r.images);
  j["slices"] = r.images.size();
  if (!r.images.empty() && r.images.front().header.geometry.hasSpacing)
    j["spacing"] = InfoJson::array(
        {r.images.front().header.geometry.spacingX, r.images.front().header.geometry.spacingY, nullptr});
  else
    j["spacing"] = nullptr;
  j["origin"] = nullptr;
  j["orientation"] = nullptr;
  j["min"] = s.min;
  j["max"] = s.max;
  j["mean"] = s.mean;
  if (failed > 0)
    j["volume_error"] = std::to_string(failed) + " of " + std::to_string(se.imageCount) +
                        " images could not be read; no volume built";
  return j;
}

InfoJson catalogueInfo(const Catalogue& cat) {
  std::vector<LoadError> errors = cat.errors;
  const std::vector<const CatalogueSeries*> all = cat.allSeries();
  const auto indexOf = [&all](const CatalogueSeries* se) {
    return static_cast<std::size_t>(std::find(all.begin(), all.end(), se) - all.begin());
  };
  InfoJson studies = InfoJson::array();
  for (const auto& st : cat.studies) {
    InfoJson js;
    js["study_instance_uid"] = st.studyInstanceUid;
    js["description"] = st.description;
    js["date"] = st.date;
    InfoJson series = InfoJson::array();
    for (const auto& se : st.series) {
      InfoJson numbered{{"index", indexOf(&se)}};
      numbered.update(seriesInfo(se, errors));
      series.push_back(std::move(numbered));
    }
    js["series"] = std::move(series);
    studies.push_back(std::move(js));
  }
  InfoJson categories = InfoJson::array();
  for (Category c : {Category::XRay, Category::Ct, Category::Mri, Category::Other}) {
    const auto entries = cat.entries(c);
    if (entries.empty()) continue;
    InfoJson jc;
    jc["name"] = categoryName(c);
    InfoJson list = InfoJson::array();
    for (const auto* e : entries)
      list.push_back(InfoJson{{"index", indexOf(e)},
                              {"series_instance_uid", e->seriesInstanceUid},
                              {"modality", e->modality},
                              {"description", e->description},
                              {"date", e->date},
                              {"images", e->imageCount}});
    jc["entries"] = std::move(list);
    categories.push_back(std::move(jc));
  }
  InfoJson jerr = InfoJson::array();
  for (const auto& e : errors) jerr.push_back(InfoJson{{"file", e.file.string()}, {"reason", e.reason}});
  InfoJson j;
  j["path"] = cat.root.string();
  j["dicomdir"] = cat.fromDicomdir;
  j["categories"] = std::move(categories);
  j["studies"] = std::move(studies);
  j["errors"] = std::move(jerr);
  return j;
}

std::string imageInfoText(const InfoJson& image) {
  std::ostringstream out;
  for (const auto& [k, v] : image.items())
    out << std::left << std::setw(22) << k << ' ' << (v.is_string() ? v.get<std::string>() : v.dump())
        << '\n';
  return out.str();
}

std::string catalogueInfoText(const InfoJson& catalogue) {
  std::ostringstream out;
  const std::size_t studies = catalogue["studies"].size();
  const std::size_t errors = catalogue["errors"].size();
  out << catalogue["path"].get<std::string>() << ": " << studies << " stud" << (studies == 1 ? "y" : "ies")
      << ", " << errors << " error" << (errors == 1 ? "" : "s") << '\n';
  for (const auto& st : catalogue["studies"]) {
    for (const auto& se : st["series"]) {
      out << "  [" << se["index"].get<std::size_t>() << "] " << std::left << std::setw(6)
          << se["category"].get<std::string>() << ' ' << prettyDate(se["date"].get<std::string>()) << "  "
          << std::setw(3) << se["modality"].get<std::string>() << "  " << se["description"].get<std::string>()
          << "  (" << se["images"].get<std::size_t>() << " images";
      if (se.contains("size"))
        out << ", " << se["size"].dump() << " voxels of " << se["spacing"].dump() << " mm";
      out << ")\n";
      if (se.contains("volume_error"))
        out << "         volume: " << se["volume_error"].get<std::string>() << '\n';
      if (se.contains("warnings"))
        for (const auto& w : se["warnings"]) out << "         warning: " << w.get<std::string>() << '\n';
    }
  }
  for (const auto& e : catalogue["errors"])
    out << "  error: " << e["file"].get<std::string>() << ": " << e["reason"].get<std::string>() << '\n';
  return out.str();
}

}  // namespace ts::scans
