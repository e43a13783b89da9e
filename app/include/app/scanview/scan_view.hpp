#pragma once
// The scan view (thesis §4.1–4.3: "selected scans open on the second monitor"):
// the selected X-ray image or CT/MR slice fitted to a second output with its
// window/level, labelled with modality, series description, date, position
// ("slice 12/96", "image 2/3") and orientation letters from the direction
// cosines. The ring menu drives it through open / next / previous /
// setWindow / close. Drawing goes through the engine onto any RenderTarget
// (a second window or an off-screen target).
#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "engine/renderer.hpp"
#include "scans/catalogue.hpp"
#include "scans/scan_image.hpp"
#include "scans/series_volume.hpp"

namespace ts::scanview {

// Orientation letters of a direction in patient space (LPS): the dominant
// axes, strongest first, e.g. "L", "PH" for an oblique direction.
std::string orientationLetters(const std::array<double, 3>& direction);

// What the surgeon (ring menu, keys, pedal) can ask of an open scan view.
enum class ScanCommand { Next, Previous, WiderWindow, NarrowerWindow, LevelUp, LevelDown, ResetWindow };

// A catalogue entry read into memory, ready to show: the reading part of
// ScanView::open (DICOM decoding, no drawing), safe on a worker thread.
struct ScanContent {
  std::optional<scans::SeriesVolume> volume;  // CT/MR: the series as a volume
  std::vector<scans::ScanImage> images;       // X-ray: every file of the study
  std::string date;                           // the study date shown in the title
};
Result<ScanContent> readScanContent(const scans::CatalogueSeries& entry);

class ScanView {
 public:
  // CT/MR entries open as a volume (slices in position order), X-ray entries
  // as their images (every frame of every file). The first image/the middle slice is shown.
  // open(entry) = openContent(readScanContent(entry)).
  Status open(const scans::CatalogueSeries& entry);
  Status openContent(ScanContent content);
  Status openVolume(scans::SeriesVolume volume, std::string date);
  Status openImages(std::vector<scans::ScanImage> images);
  void close();
  [[nodiscard]] bool isOpen() const { return count() > 0; }

  void next();
  void previous();
  // Shows slice or image `index` (0-based; positionLabel counts from 1). An
  // index past the last is an error and changes nothing.
  Status show(std::size_t index);
  void setWindow(const scans::Window& window);
  // Applies a command: next/previous image or slice (stopping at the ends), the
  // window width ×/÷ 1.25, the level ± 1/10 of the width, or back to the window
  // the scan opened with. No effect when nothing is open.
  void apply(ScanCommand command);
  [[nodiscard]] scans::Window window() const { return window_; }
  [[nodiscard]] std::size_t index() const { return index_; }
  [[nodiscard]] std::size_t count() const;

  [[nodiscard]] std::string positionLabel() const;  // "slice 12/96" or "image 2/3" (1-based)
  [[nodiscard]] std::string titleLabel() const;     // modality · description · date
  // Letters at the image's left, right, top and bottom edges.
  [[nodiscard]] std::array<std::string, 4> edgeLetters() const;
  // The windowed current image, 8-bit BGR at its own size.
  [[nodiscard]] cv::Mat currentImage() const;

  // Fills `frame` (and `canvas`, the letterboxed image it points at) for a target of the given size.
  void compose(int width, int height, cv::Mat& canvas, gfx::FrameContent& frame) const;

 private:
  std::optional<scans::SeriesVolume> volume_;
  std::vector<scans::ScanImage> images_;
  std::vector<std::pair<std::size_t, unsigned>> frames_;  // (image, frame) per shown image
  std::string modality_, description_, date_;
  scans::Window window_{};
  scans::Window openedWindow_{};
  std::size_t index_ = 0;
};

}  // namespace ts::scanview
