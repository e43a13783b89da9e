#pragma once
// The patient folder as the ring menu shows it: studies -> series, grouped
// into X-ray / CT / MRI, newest first within a category.
#include <filesystem>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace ts::scans {

enum class Category { XRay, Ct, Mri, Other };

// X-ray: CR, DX, RF, XA, MG; CT; MRI: MR; anything else Other.
Category categoryOf(const std::string& modality);
const char* categoryName(Category category);  // "X-ray", "CT", "MRI", "Other"

struct LoadError {
  std::filesystem::path file;
  std::string reason;  // without the file name
};

struct CatalogueSeries {
  std::string seriesInstanceUid;
  std::string studyInstanceUid;
  std::string modality;
  Category category = Category::Other;
  std::string description;  // SeriesDescription, else StudyDescription
  std::string date;         // YYYYMMDD: SeriesDate, else StudyDate, else ContentDate
  std::string time;
  int seriesNumber = 0;
  std::size_t imageCount = 0;                // instances (files) in the series
  std::size_t frameCount = 0;                // frames over all instances
  std::vector<std::filesystem::path> files;  // sorted by path (not slice order)
};

struct CatalogueStudy {
  std::string studyInstanceUid;
  std::string description;
  std::string date;
  std::string time;
  std::vector<CatalogueSeries> series;  // newest first
};

struct Catalogue {
  std::filesystem::path root;
  bool fromDicomdir = false;
  std::vector<CatalogueStudy> studies;  // newest first
  std::vector<LoadError> errors;        // files that could not be read, with reasons

  // The menu's entries of one category, newest first (date, time, then series number).
  [[nodiscard]] std::vector<const CatalogueSeries*> entries(Category category) const;
  [[nodiscard]] std::vector<const CatalogueSeries*> allSeries() const;
};

// Catalogues a file, a folder (recursively) or a DICOMDIR (a DICOMDIR file
// given directly, or one at the top of the folder: only the files it
// references are read). Unreadable files land in Catalogue::errors; the call
// fails only when `path` itself cannot be read.
Result<Catalogue> scanFolder(const std::filesystem::path& path);

// Strips a leading "<file>: " from a Result message.
std::string reasonWithoutFile(const std::string& message, const std::filesystem::path& file);

}  // namespace ts::scans
