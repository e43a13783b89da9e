// The phantom: files written with GDCM read back to the in-memory volumes,
// geometry as numbers, plausible values, catalogue, and dcmdump as an
// independent reader.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "scan_test_support.hpp"
#include "scans/catalogue.hpp"
#include "scans/display.hpp"
#include "scans/phantom.hpp"
#include "scans/series_volume.hpp"

namespace ts::scans {
namespace {
namespace fs = std::filesystem;

using test::filesIn;

// LPS point -> nearest voxel value, via the inverse of the axial transform.
float valueAt(const SeriesVolume& v, double x, double y, double z) {
  const double i = (x - v.origin[0]) / v.spacing[0];
  const double j = (y - v.origin[1]) / v.spacing[1];
  const double k = (z - v.origin[2]) / v.spacing[2];
  return v.at(static_cast<unsigned>(std::lround(i)), static_cast<unsigned>(std::lround(j)),
              static_cast<unsigned>(std::lround(k)));
}

TEST(Phantom, CtSeriesReadsBackToTheInMemoryVolume) {
  auto fromFiles = loadSeriesVolume(filesIn(test::phantomDir() / "CT"));
  ASSERT_TRUE(fromFiles.ok()) << fromFiles.message();
  const SeriesVolume memory = phantom::ctVolume();
  EXPECT_EQ(fromFiles->columns, 256u);
  EXPECT_EQ(fromFiles->rows, 256u);
  EXPECT_EQ(fromFiles->slices, 96u);
  EXPECT_EQ(fromFiles->voxels, memory.voxels);
  EXPECT_EQ(fromFiles->padding, memory.padding);
  for (std::size_t i = 0; i < 16; ++i)
    EXPECT_NEAR(fromFiles->indexToPatient[i], memory.indexToPatient[i], 1e-9) << i;
  EXPECT_TRUE(fromFiles->warnings.empty());
}

TEST(Phantom, CtGeometryAsNumbers) {
  auto v = loadSeriesVolume(filesIn(test::phantomDir() / "CT"));
  ASSERT_TRUE(v.ok()) << v.message();
  EXPECT_DOUBLE_EQ(v->spacing[0], 1.5);
  EXPECT_DOUBLE_EQ(v->spacing[1], 1.5);
  EXPECT_NEAR(v->spacing[2], 1.5, 1e-9);
  const auto p0 = v->patientPosition(0, 0, 0);
  const auto p1 = v->patientPosition(255, 255, 95);
  EXPECT_NEAR(p0[0], -191.25, 1e-9);
  EXPECT_NEAR(p0[1], -191.25, 1e-9);
  EXPECT_NEAR(p0[2], -150.0, 1e-9);
  EXPECT_NEAR(p1[0], 191.25, 1e-9);
  EXPECT_NEAR(p1[1], 191.25, 1e-9);
  EXPECT_NEAR(p1[2], -7.5, 1e-9);
  EXPECT_NEAR(v->normal[2], 1.0, 1e-12);
  // Slice 0 is the most inferior: file CT0096 (instance 96), not CT0001.
  EXPECT_EQ(v->files.front().filename(), "CT0096");
  EXPECT_EQ(v->files.back().filename(), "CT0001");
  // The 16-bit view is exact for CT and maps back to HU.
  const Volume16 u = toUint16(*v);
  ASSERT_TRUE(u.exact);
  EXPECT_EQ(u.slope, 1.0);
  for (std::size_t i = 0; i < v->voxels.size(); i += 997)
    EXPECT_EQ(u.voxels[i] * u.slope + u.intercept, v->voxels[i]);
}

TEST(Phantom, CtValuesArePlausibleHounsfieldUnits) {
  const SeriesVolume v = phantom::ctVolume();
  EXPECT_EQ(valueAt(v, 0, -150, -60), -1000.0f);        // air in front of the patient
  EXPECT_NEAR(valueAt(v, -90, -20, -40), 60.0, 40.0);   // liver
  EXPECT_NEAR(valueAt(v, 14, 28, -50), 260.0, 40.0);    // aorta, contrast
  EXPECT_NEAR(valueAt(v, -72, 52, -108), 110.0, 40.0);  // right kidney medulla
  EXPECT_NEAR(valueAt(v, 0, 55, -50), 230.0, 40.0);     // vertebral body (cancellous)
  EXPECT_NEAR(valueAt(v, 0, 55, -60), 90.0, 40.0);      // intervertebral disc
  EXPECT_GT(valueAt(v, 0, 82 + 10.5, -50), 600.0f);     // vertebral arch
  EXPECT_NEAR(valueAt(v, 0, -100, -60), -100.0, 40.0);  // subcutaneous fat
  // Padding outside the reconstruction circle is flagged, not counted.
  ASSERT_FALSE(v.padding.empty());
  EXPECT_EQ(v.padding[0], 1);
  EXPECT_EQ(computeStats(v).min, -1000.0);
}

// The second CT series: the same slab reconstructed at 3 mm with a sharp kernel,
// its own series, shown in the bone window, noisier than the 1.5 mm series.
TEST(Phantom, CtBoneSeriesIsTheSameSlabThickerInTheBoneWindow) {
  auto bone = loadSeriesVolume(filesIn(test::phantomDir() / "CTB"));
  ASSERT_TRUE(bone.ok()) << bone.message();
  const SeriesVolume memory = phantom::ctBoneVolume();
  EXPECT_EQ(bone->voxels, memory.voxels);
  EXPECT_EQ(bone->padding, memory.padding);
  EXPECT_TRUE(bone->warnings.empty());
  EXPECT_EQ(bone->columns, 256u);
  EXPECT_EQ(bone->slices, 48u);
  EXPECT_DOUBLE_EQ(bone->spacing[0], 1.5);
  EXPECT_NEAR(bone->spacing[2], 3.0, 1e-9);
  // Slice centres -149.25 .. -8.25 mm: the slab of the 1.5 mm series (-150.75 .. -6.75 mm) exactly.
  EXPECT_NEAR(bone->patientPosition(0, 0, 0)[2], -149.25, 1e-9);
  EXPECT_NEAR(bone->patientPosition(0, 0, 47)[2], -8.25, 1e-9);
  EXPECT_EQ(bone->files.front().filename(), "CB0048");
  ASSERT_TRUE(bone->window.has_value());
  EXPECT_EQ(bone->window->centre, 400.0);
  EXPECT_EQ(bone->window->width, 1800.0);
  const SeriesVolume thin = phantom::ctVolume();
  EXPECT_NE(bone->seriesInstanceUid, thin.seriesInstanceUid);
  // Same tissue values; the noise over a block of liver is 14 HU against 8 HU.
  const auto spread = [](const SeriesVolume& v, double z) {
    double sum = 0, sum2 = 0;
    int n = 0;
    for (double x = -100; x <= -80; x += 1.5)
      for (double y = -30; y <= -10; y += 1.5) {
        const double h = valueAt(v, x, y, z);
        sum += h;
        sum2 += h * h;
        ++n;
      }
    const double mean = sum / n;
    return std::pair{mean, std::sqrt(sum2 / n - mean * mean)};
  };
  const auto [boneMean, boneSd] = spread(*bone, -41.25);
  const auto [thinMean, thinSd] = spread(thin, -41.25);
  EXPECT_NEAR(boneMean, 60.0, 10.0);
  EXPECT_NEAR(thinMean, 60.0, 10.0);
  EXPECT_NEAR(boneSd, 14.0, 2.5);
  EXPECT_NEAR(thinSd, 8.0, 2.0);
}

TEST(Phantom, MrSeriesIsT1LikeAndMatchesTheFiles) {
  auto fromFiles = loadSeriesVolume(filesIn(test::phantomDir() / "MR"));
  ASSERT_TRUE(fromFiles.ok()) << fromFiles.message();
  const SeriesVolume memory = phantom::mrVolume();
  EXPECT_EQ(fromFiles->voxels, memory.voxels);
  EXPECT_EQ(fromFiles->slices, 48u);
  EXPECT_EQ(fromFiles->modality, "MR");
  const double fat = valueAt(memory, 0, -100, -60);
  const double liver = valueAt(memory, -90, -20, -40);
  const double muscle = valueAt(memory, 0, -84, -60);
  const double csf = valueAt(memory, 0, 82, -60);
  EXPECT_GT(fat, liver);  // T1: fat bright, liver brighter than muscle, fluid dark
  EXPECT_GT(liver, muscle);
  EXPECT_GT(muscle, csf);
}

TEST(Phantom, XrayImages) {
  const auto files = filesIn(test::phantomDir() / "DX");
  ASSERT_EQ(files.size(), 3u);
  auto ap = readScanImage(files[0]);
  auto lat = readScanImage(files[1]);
  auto old = readScanImage(files[2]);
  ASSERT_TRUE(ap.ok() && lat.ok() && old.ok());
  EXPECT_EQ(ap->header.modality, "DX");
  EXPECT_EQ(ap->header.photometric, "MONOCHROME2");
  EXPECT_EQ(lat->header.photometric, "MONOCHROME1");
  EXPECT_EQ(old->header.bitsAllocated, 8u);
  // AP: the spine (midline) attenuates more than the flank.
  const unsigned row = 120;
  const auto& h = ap->header;
  EXPECT_GT(ap->values[row * h.columns + h.columns / 2], ap->values[row * h.columns + h.columns / 2 + 100]);
  // Outside the body there is no attenuation: black on MONOCHROME2, and on
  // MONOCHROME1 (stored white) it still displays black once inverted.
  EXPECT_EQ(ap->values[row * h.columns + 2], 0.0f);
  auto shown = renderFrame(*lat, 0);
  ASSERT_TRUE(shown.ok());
  EXPECT_EQ(shown->pixels[row * lat->header.columns + 2], 0);
  EXPECT_GT(shown->pixels[row * lat->header.columns + lat->header.columns / 2], 100);
}

TEST(Phantom, CatalogueGroupsAndOrdersNewestFirst) {
  auto cat = scanFolder(test::phantomDir());
  ASSERT_TRUE(cat.ok()) << cat.message();
  EXPECT_TRUE(cat->errors.empty());
  EXPECT_EQ(cat->studies.size(), 4u);
  const auto xray = cat->entries(Category::XRay);
  ASSERT_EQ(xray.size(), 2u);
  EXPECT_EQ(xray[0]->date, "20261105");
  EXPECT_EQ(xray[0]->imageCount, 2u);
  EXPECT_EQ(xray[1]->date, "20260914");
  EXPECT_EQ(xray[1]->imageCount, 1u);
  // Two CT series of one study: the menu's CT opens the 1.5 mm series (lower series number), Next the bone
  // one.
  const auto ct = cat->entries(Category::Ct);
  ASSERT_EQ(ct.size(), 2u);
  EXPECT_EQ(ct[0]->imageCount, 96u);
  EXPECT_EQ(ct[0]->description, "Abdomen portal venous 1.5 mm");
  EXPECT_EQ(ct[0]->seriesNumber, 3);
  EXPECT_EQ(ct[1]->imageCount, 48u);
  EXPECT_EQ(ct[1]->description, "Abdomen bone 3 mm");
  EXPECT_EQ(ct[1]->seriesNumber, 4);
  EXPECT_EQ(ct[0]->studyInstanceUid, ct[1]->studyInstanceUid);
  const auto mr = cat->entries(Category::Mri);
  ASSERT_EQ(mr.size(), 1u);
  EXPECT_EQ(mr[0]->imageCount, 48u);
  EXPECT_TRUE(cat->entries(Category::Other).empty());
}

TEST(Phantom, UidsAreValidAndDeterministic) {
  const auto a = phantom::ctSlices();
  const auto b = phantom::ctSlices();
  ASSERT_EQ(a.size(), b.size());
  std::set<std::string> seen;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].values, b[i].values);
    const std::string& uid = a[i].header.sopInstanceUid;
    EXPECT_EQ(uid, b[i].header.sopInstanceUid);
    EXPECT_LE(uid.size(), 64u);
    EXPECT_EQ(uid.rfind(phantom::kUidRoot, 0), 0u);
    EXPECT_EQ(uid.find_first_not_of("0123456789."), std::string::npos);
    EXPECT_EQ(uid.find(".0"), std::string::npos);  // no leading zeros in components
    EXPECT_TRUE(seen.insert(uid).second);
  }
  // The bone series' instances are others again (one study, two series).
  for (const ScanImage& im : phantom::ctBoneSlices()) {
    EXPECT_EQ(im.header.sopInstanceUid.rfind(phantom::kUidRoot, 0), 0u);
    EXPECT_TRUE(seen.insert(im.header.sopInstanceUid).second) << im.header.sopInstanceUid;
  }
}

// dcmtk's dcmdump is an independent parser: every phantom file must parse
// with no warning or error.
TEST(Phantom, DcmdumpReadsEveryFileWithoutComplaint) {
  std::vector<fs::path> all;
  for (const char* sub : {"CT", "CTB", "MR", "DX"})
    for (const auto& f : filesIn(test::phantomDir() / sub)) all.push_back(f);
  ASSERT_EQ(all.size(), 195u);
  // One dcmdump process per batch of files keeps this fast.
  for (std::size_t start = 0; start < all.size(); start += 50) {
    std::string cmd = "dcmdump -q";
    for (std::size_t i = start; i < std::min(all.size(), start + 50); ++i)
      cmd += " '" + all[i].string() + "'";
    std::string out;
    const int rc = test::runCommand(cmd + " >/dev/null", out);
    EXPECT_EQ(rc, 0) << out;
    EXPECT_EQ(out, "") << "dcmdump complained: " << out;
  }
  // dcmdump really parsed the pixel data element of a CT slice.
  std::string out;
  ASSERT_EQ(
      test::runCommand("dcmdump +P PixelData '" + (test::phantomDir() / "CT" / "CT0001").string() + "'", out),
      0);
  EXPECT_NE(out.find("OW"), std::string::npos) << out;
  EXPECT_NE(out.find("131072"), std::string::npos) << out;
}

}  // namespace
}  // namespace ts::scans

namespace ts::scans {
namespace {

// A DICOMDIR written by dcmtk's dcmmkdir (which also checks the files
// against the General Purpose profile and says nothing): only the files it
// references are catalogued (a stray file next to them is not read).
// (GDCM 3.0.21's gdcmgendir lists some files twice and drops others.)
TEST(Phantom, CatalogueFromDicomdir) {
  const fs::path dir = test::tempDir("dicomdir");
  fs::copy(test::phantomDir(), dir, fs::copy_options::recursive);
  std::string out;
  ASSERT_EQ(test::runCommand("cd '" + dir.string() + "' && dcmmkdir +r", out), 0) << out;
  EXPECT_EQ(out, "");
  std::ofstream(dir / "CT" / "STRAY") << "not listed, not DICOM";
  for (const fs::path& p : {dir / "DICOMDIR", dir}) {
    auto cat = scanFolder(p);
    ASSERT_TRUE(cat.ok()) << cat.message();
    EXPECT_TRUE(cat->fromDicomdir);
    EXPECT_TRUE(cat->errors.empty()) << cat->errors.front().file << ": " << cat->errors.front().reason;
    ASSERT_EQ(cat->entries(Category::Ct).size(), 2u);
    EXPECT_EQ(cat->entries(Category::Ct)[0]->imageCount, 96u);
    EXPECT_EQ(cat->entries(Category::Ct)[1]->imageCount, 48u);
    EXPECT_EQ(cat->entries(Category::Mri)[0]->imageCount, 48u);
    EXPECT_EQ(cat->entries(Category::XRay).size(), 2u);
    auto v = loadSeriesVolume(cat->entries(Category::Ct)[0]->files);
    ASSERT_TRUE(v.ok()) << v.message();
  }
}

}  // namespace
}  // namespace ts::scans
