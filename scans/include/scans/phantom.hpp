#pragma once
// The embedded demo patient: an analytic torso (liver, spleen, stomach,
// kidneys, spine, ribs, aorta/IVC and renal/hepatic vessels) sampled as two CT
// series of one study (HU: a thin soft-tissue and a thick bone-kernel
// reconstruction), a T1-like MR series of the same anatomy in the same frame of
// reference, and three DX projections. Deterministic: the same bytes every
// run; UIDs derive from kPhantomUidRoot.
#include <filesystem>
#include <vector>

#include "core/result.hpp"
#include "scans/scan_image.hpp"
#include "scans/series_volume.hpp"

namespace ts::scans::phantom {

// 2.25.<UUID 7f1c5a0e-3b2d-4c8e-9a41-6d0b2e5f8c13 as a decimal>: a root of
// our own (ITU-T X.667), arcs below it assigned here.
inline constexpr const char* kUidRoot = "2.25.168959166321096273654168891292586576915";

enum class Tissue {
  Air,
  Fat,
  Muscle,
  AbdominalFat,
  Bowel,
  Liver,
  Spleen,
  StomachWall,
  StomachGas,
  KidneyCortex,
  KidneyMedulla,
  RenalPelvis,
  CorticalBone,
  CancellousBone,
  Disc,
  Csf,
  Aorta,
  Ivc,
  PortalVein,
  HepaticVein,
};

// Tissue at an LPS point (mm).
Tissue tissueAt(double x, double y, double z);
double ctHu(Tissue t);
double mrT1(Tissue t);

// CT: 256×256×96, 1.5 mm isotropic, axial, uint16 12-bit stored, intercept
// -1024, padding outside the 380 mm reconstruction circle.
inline constexpr unsigned kCtSize = 256;
inline constexpr unsigned kCtSlices = 96;
inline constexpr double kCtSpacing = 1.5;
inline constexpr double kCtFirstSliceZ = -150.0;  // the most inferior slice centre (mm)
// CT bone: the same 256×256 grid, 48 slices 3 mm apart over the same slab, bone
// window (L 400, W 1800), the noise of a sharp kernel (σ 14 HU: at most 3.5 σ,
// so stomach gas, −950 HU, stays above air and clear of the padding value).
inline constexpr unsigned kCtBoneSlices = 48;
inline constexpr double kCtBoneSliceSpacing = 3.0;
inline constexpr double kCtBoneNoiseHu = 14.0;
// MR: 128×128×48, 3 mm isotropic, same frame of reference.
inline constexpr unsigned kMrSize = 128;
inline constexpr unsigned kMrSlices = 48;
inline constexpr double kMrSpacing = 3.0;

std::vector<ScanImage> ctSlices();
std::vector<ScanImage> ctBoneSlices();
std::vector<ScanImage> mrSlices();
// AP (MONOCHROME2, 16-bit), lateral (MONOCHROME1, 16-bit) in one series;
// an older AP (8-bit) in another study.
std::vector<ScanImage> dxImages();

// The in-memory volumes, identical to reading the written series back.
SeriesVolume ctVolume();
SeriesVolume ctBoneVolume();
SeriesVolume mrVolume();

// Writes DIR/CT/CT0001..CT0096, DIR/CTB/CB0001..CB0048, DIR/MR/MR0001..MR0048,
// DIR/DX/DX0001..DX0003
// (ISO 9660-safe names); returns the files written.
Result<std::vector<std::filesystem::path>> write(const std::filesystem::path& dir);

}  // namespace ts::scans::phantom
