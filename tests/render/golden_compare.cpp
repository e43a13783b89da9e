#include "golden_compare.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace ts::testing {

Result<GoldenTolerance> readTolerance(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return makeError(file.string() + ": cannot read (run tools/update-golden to create it)");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false, /*ignore_comments=*/true);
  if (j.is_discarded() || !j.is_object()) return makeError(file.string() + ": expected a JSON object");
  GoldenTolerance t;
  for (auto [key, field] :
       {std::pair{"max_abs_diff", &t.maxAbsDiff}, std::pair{"max_failing_fraction", &t.maxFailingFraction},
        std::pair{"fail_threshold", &t.failThreshold}}) {
    auto it = j.find(key);
    if (it == j.end()) return makeError(file.string() + ": /" + key + ": required key is missing");
    if (!it->is_number()) return makeError(file.string() + ": /" + key + ": expected a number");
    *field = it->get<double>();
    if (*field < 0 || *field > 1)
      return makeError(file.string() + ": /" + key + ": expected a value in [0, 1]");
  }
  if (t.failThreshold > t.maxAbsDiff)
    return makeError(file.string() +
                     ": /fail_threshold: larger than max_abs_diff, so it would never count a pixel");
  return t;
}

OIIO::ImageBuf toImageBuf(const cv::Mat& bgr) {
  CV_Assert(bgr.type() == CV_8UC3);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  OIIO::ImageBuf buf(OIIO::ImageSpec(rgb.cols, rgb.rows, 3, OIIO::TypeDesc::UINT8));
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, rgb.data, OIIO::AutoStride,
                 static_cast<OIIO::stride_t>(rgb.step[0]));
  return buf;
}

GoldenVerdict compareToReference(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& reference,
                                 const GoldenTolerance& tolerance) {
  const OIIO::ImageSpec& a = actual.spec();
  const OIIO::ImageSpec& r = reference.spec();
  std::ostringstream s;
  if (a.width != r.width || a.height != r.height || a.nchannels != r.nchannels) {
    s << "size differs: actual " << a.width << "x" << a.height << "x" << a.nchannels << ", reference "
      << r.width << "x" << r.height << "x" << r.nchannels;
    return {false, s.str()};
  }
  // warnThreshold = failThreshold: warnings add nothing to the verdict.
  const auto c = OIIO::ImageBufAlgo::compare(actual, reference, static_cast<float>(tolerance.failThreshold),
                                             static_cast<float>(tolerance.failThreshold));
  // OIIO 2.4 also raises `error` whenever any value fails the threshold (nfail > 0): that is
  // judged below against max_failing_fraction; only an error without failing values is one.
  if (c.error && c.nfail == 0)
    return {false, "ImageBufAlgo::compare failed: " + actual.geterror() + reference.geterror()};
  const double pixels = static_cast<double>(a.width) * a.height;
  const double failingFraction = static_cast<double>(c.nfail) / pixels;
  const bool passed = c.maxerror <= tolerance.maxAbsDiff && failingFraction <= tolerance.maxFailingFraction;
  s << "max abs diff " << c.maxerror << " (limit " << tolerance.maxAbsDiff << ") at pixel (" << c.maxx << ", "
    << c.maxy << ") channel " << c.maxc << "; " << c.nfail << " pixels differ by more than "
    << tolerance.failThreshold << " = fraction " << failingFraction << " (limit "
    << tolerance.maxFailingFraction << "); mean error " << c.meanerror;
  return {passed, s.str()};
}

Result<FailureImages> writeFailureImages(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& reference,
                                         const fs::path& dir, const std::string& name) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return makeError(dir.string() + ": cannot create: " + ec.message());
  FailureImages out{dir / (name + ".actual.png"), dir / (name + ".diff.png")};
  if (!actual.write(out.actual.string()))
    return makeError(out.actual.string() + ": cannot write: " + actual.geterror());
  if (actual.spec().width != reference.spec().width || actual.spec().height != reference.spec().height ||
      actual.spec().nchannels != reference.spec().nchannels) {
    // No per-pixel difference exists; the diff image is the actual frame's size, black.
    OIIO::ImageBuf black(actual.spec());
    OIIO::ImageBufAlgo::zero(black);
    if (!black.write(out.diff.string()))
      return makeError(out.diff.string() + ": cannot write: " + black.geterror());
    return out;
  }
  OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(actual, reference);
  OIIO::ImageBuf amplified = OIIO::ImageBufAlgo::mul(diff, kDiffGain);
  if (amplified.has_error()) return makeError(out.diff.string() + ": " + amplified.geterror());
  amplified.set_write_format(OIIO::TypeDesc::UINT8);
  if (!amplified.write(out.diff.string()))
    return makeError(out.diff.string() + ": cannot write: " + amplified.geterror());
  return out;
}

}  // namespace ts::testing

namespace ts::testing {

namespace {

// TOOLSIGHT_UPDATE_GOLDEN=1 (tools/update-golden; "dry" only reports): the frame becomes the
// reference when it differs from it by anything; a missing tolerance file gets
// the default one. The assertion passes and says what it did, so the update
// run lists new and changed references for review.
::testing::AssertionResult updateReference(const OIIO::ImageBuf& actual, const fs::path& refPath,
                                           const fs::path& tolPath, const std::string& name) {
  std::string what = "unchanged";
  if (!fs::exists(refPath)) {
    what = "new";
  } else {
    OIIO::ImageBuf reference(refPath.string());
    const bool readable = reference.read(0, 0, /*force=*/true, OIIO::TypeDesc::UINT8);
    if (!readable || !compareToReference(actual, reference, GoldenTolerance{}).passed) what = "changed";
  }
  const bool dryRun = std::string(std::getenv("TOOLSIGHT_UPDATE_GOLDEN")) == "dry";
  if (dryRun) {
    std::printf("update-golden: %s %s (dry run)\n", what.c_str(), refPath.string().c_str());
    return ::testing::AssertionSuccess() << name << ": " << what;
  }
  if (what != "unchanged" && !actual.write(refPath.string()))
    return ::testing::AssertionFailure() << refPath.string() << ": cannot write: " << actual.geterror();
  if (!fs::exists(tolPath)) {
    std::ofstream tol(tolPath);
    tol << kDefaultTolerance << "\n";
    if (!tol) return ::testing::AssertionFailure() << tolPath.string() << ": cannot write";
    what += ", default tolerance written (review it)";
  }
  std::printf("update-golden: %s %s\n", what.c_str(), refPath.string().c_str());
  return ::testing::AssertionSuccess() << name << ": " << what;
}

}  // namespace

::testing::AssertionResult matchesGolden(const cv::Mat& bgr, const fs::path& goldenDir,
                                         const std::string& name, const fs::path& failureDir) {
  const OIIO::ImageBuf actual = toImageBuf(bgr);
  const fs::path refPath = goldenDir / (name + ".png");
  const fs::path tolPath = goldenDir / (name + ".json");
  auto fail = [&](const std::string& why, const OIIO::ImageBuf& reference) {
    auto r = ::testing::AssertionFailure() << name << ": " << why;
    auto written = writeFailureImages(actual, reference, failureDir, name);
    if (written)
      r << "\n  actual: " << written->actual.string() << "\n  diff:   " << written->diff.string();
    else
      r << "\n  (could not write the failure images: " << written.message() << ")";
    r << "\n  reference: " << refPath.string();
    return r;
  };
  if (const char* update = std::getenv("TOOLSIGHT_UPDATE_GOLDEN");
      update != nullptr && (std::string(update) == "1" || std::string(update) == "dry"))
    return updateReference(actual, refPath, tolPath, name);
  if (!fs::exists(refPath))
    return fail("no reference " + refPath.string() +
                    "; run tools/update-golden, look at the new image and commit it with its tolerance file",
                actual);
  auto tolerance = readTolerance(tolPath);
  if (!tolerance) return fail(tolerance.message(), actual);
  OIIO::ImageBuf reference(refPath.string());
  if (!reference.read(0, 0, /*force=*/true, OIIO::TypeDesc::UINT8))
    return fail(refPath.string() + ": cannot read: " + reference.geterror(), actual);
  const GoldenVerdict verdict = compareToReference(actual, reference, *tolerance);
  if (!verdict.passed) return fail("differs from its reference: " + verdict.summary, reference);
  std::error_code ec;
  fs::remove(failureDir / (name + ".actual.png"), ec);
  fs::remove(failureDir / (name + ".diff.png"), ec);
  return ::testing::AssertionSuccess() << name << ": " << verdict.summary;
}

}  // namespace ts::testing
