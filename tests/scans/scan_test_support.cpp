#include "scan_test_support.hpp"

#include <fcntl.h>
#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmImageReader.h>
#include <gdcmImageWriter.h>
#include <gdcmReader.h>
#include <gdcmWriter.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "scans/phantom.hpp"

namespace ts::scans::test {
namespace fs = std::filesystem;

namespace {
struct Cleanup {
  std::vector<fs::path> dirs;
  ~Cleanup() {
    for (const auto& d : dirs) {
      std::error_code ec;
      fs::remove_all(d, ec);
    }
  }
};
Cleanup& cleanup() {
  static Cleanup c;
  return c;
}
}  // namespace

fs::path tempDir(const std::string& name) {
  const fs::path d =
      fs::path(TOOLSIGHT_BINARY_DIR) / "test-scans" / (name + "-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(d, ec);
  fs::create_directories(d);
  cleanup().dirs.push_back(d);
  return d;
}

// gtest_discover_tests runs every test in its own process, so the phantom is
// written once per build of the test binary and shared: a stamp (the
// executable's mtime) says which build wrote it; flock() serialises writers.
const fs::path& phantomDir() {
  static const fs::path dir = [] {
    const fs::path base = fs::path(TOOLSIGHT_BINARY_DIR) / "test-scans";
    fs::create_directories(base);
    const fs::path d = base / "phantom";
    std::error_code ec;
    const auto exeTime = fs::last_write_time("/proc/self/exe", ec);
    const std::string stamp = std::to_string(exeTime.time_since_epoch().count());
    const int lock = ::open((base / "phantom.lock").c_str(), O_CREAT | O_RDWR, 0644);
    if (lock < 0 || ::flock(lock, LOCK_EX) != 0) std::abort();
    std::ifstream in(base / "phantom.stamp");
    std::string existing;
    std::getline(in, existing);
    if (existing != stamp) {
      fs::remove_all(d, ec);
      auto files = phantom::write(d);
      if (!files) std::abort();
      std::ofstream(base / "phantom.stamp") << stamp << '\n';
    }
    // Read under a shared lock held until the process exits: another test binary
    // (another stamp) regenerates the folder only under the exclusive lock, so
    // never while this one reads it (ctest runs the scan suites side by side).
    if (::flock(lock, LOCK_SH) != 0) std::abort();
    return d;
  }();
  return dir;
}

ScanImage syntheticSlice(unsigned columns, unsigned rows, const std::array<double, 3>& position,
                         const std::array<double, 3>& rowDir, const std::array<double, 3>& colDir,
                         int instance, const std::string& seriesUid) {
  ScanImage im;
  ScanHeader& h = im.header;
  h.sopClassUid = "1.2.840.10008.5.1.4.1.1.2";
  h.sopInstanceUid = seriesUid + "." + std::to_string(instance);
  h.studyInstanceUid = "1.2.3.4";
  h.seriesInstanceUid = seriesUid;
  h.modality = "CT";
  h.studyDate = h.seriesDate = "20260101";
  h.studyTime = h.seriesTime = "120000";
  h.seriesDescription = "synthetic";
  h.instanceNumber = instance;
  h.seriesNumber = 1;
  h.photometric = "MONOCHROME2";
  h.rows = rows;
  h.columns = columns;
  h.bitsAllocated = 16;
  h.bitsStored = 16;
  h.highBit = 15;
  h.pixelSigned = true;
  h.geometry.hasPosition = h.geometry.hasOrientation = h.geometry.hasSpacing = true;
  h.geometry.position = position;
  h.geometry.rowDirection = rowDir;
  h.geometry.columnDirection = colDir;
  h.geometry.spacingX = 0.8;
  h.geometry.spacingY = 0.7;
  h.geometry.sliceThickness = 2.0;
  im.samples = 1;
  im.sampleBits = 16;
  im.values.resize(static_cast<std::size_t>(rows) * columns);
  for (unsigned j = 0; j < rows; ++j)
    for (unsigned i = 0; i < columns; ++i)
      im.values[j * columns + i] =
          static_cast<float>(static_cast<int>(i * 7 + j * 13 + instance * 100) % 3000 - 1000);
  return im;
}

ScanImage rtDoseGrid(const std::vector<std::int64_t>& stored, double doseGridScaling, unsigned columns,
                     unsigned rows, unsigned frames) {
  ScanImage im = syntheticSlice(columns, rows, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1);
  ScanHeader& h = im.header;
  h.modality = "RTDOSE";
  h.sopClassUid = "1.2.840.10008.5.1.4.1.1.481.2";  // RT Dose Storage
  h.bitsAllocated = h.bitsStored = 32;
  h.highBit = 31;
  h.pixelSigned = false;
  h.frames = frames;
  h.doseGridScaling = doseGridScaling;
  im.values.clear();
  for (std::int64_t v : stored)
    im.values.push_back(static_cast<float>(static_cast<double>(v) * doseGridScaling));
  return im;
}

std::string reencode(const fs::path& in, const fs::path& out, const std::string& tsUid) {
  const gdcm::TransferSyntax ts = gdcm::TransferSyntax::GetTSType(tsUid.c_str());
  if (ts == gdcm::TransferSyntax::TS_END) return "unknown transfer syntax " + tsUid;
  gdcm::ImageReader reader;
  reader.SetFileName(in.string().c_str());
  if (!reader.Read()) return "cannot read " + in.string();
  if (ts.IsEncapsulated() || ts == gdcm::TransferSyntax::ExplicitVRBigEndian ||
      ts == gdcm::TransferSyntax::ImplicitVRLittleEndian ||
      ts == gdcm::TransferSyntax::ExplicitVRLittleEndian) {
    gdcm::ImageChangeTransferSyntax change;
    change.SetTransferSyntax(ts);
    change.SetInput(reader.GetImage());
    if (!change.Change()) return "ImageChangeTransferSyntax failed for " + tsUid;
    gdcm::ImageWriter writer;
    writer.SetFileName(out.string().c_str());
    writer.SetFile(reader.GetFile());
    writer.SetImage(change.GetOutput());
    if (!writer.Write()) return "ImageWriter failed for " + tsUid;
    return {};
  }
  // Deflated: same data set, written through zlib by gdcm::Writer.
  gdcm::Writer writer;
  writer.SetFileName(out.string().c_str());
  gdcm::File& file = reader.GetFile();
  file.GetHeader().SetDataSetTransferSyntax(ts);
  file.GetHeader().Remove(gdcm::Tag(0x0002, 0x0010));
  writer.SetFile(file);
  if (!writer.Write()) return "Writer failed for " + tsUid;
  return {};
}

bool editDataSet(const fs::path& path, const std::function<void(gdcm::DataSet&)>& edit) {
  gdcm::Reader reader;
  reader.SetFileName(path.string().c_str());
  if (!reader.Read()) return false;
  edit(reader.GetFile().GetDataSet());
  gdcm::Writer writer;
  writer.SetFileName(path.string().c_str());
  writer.SetFile(reader.GetFile());
  return writer.Write();
}

void putElement(gdcm::DataSet& ds, std::uint16_t group, std::uint16_t element, const char* vr,
                const std::string& bytes) {
  gdcm::DataElement de(gdcm::Tag(group, element));
  de.SetVR(gdcm::VR::GetVRType(vr));
  std::string b = bytes;
  if (b.size() % 2 != 0) b.push_back(' ');
  de.SetByteValue(b.data(), static_cast<std::uint32_t>(b.size()));
  ds.Replace(de);
}

std::string u16s(std::initializer_list<unsigned> values) {
  std::string out;
  for (unsigned v : values) {
    out.push_back(static_cast<char>(v & 0xFF));
    out.push_back(static_cast<char>((v >> 8) & 0xFF));
  }
  return out;
}

std::vector<unsigned char> readBytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& p, const std::vector<unsigned char>& bytes) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

int runCommand(const std::string& command, std::string& output) {
  output.clear();
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return -1;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p) != nullptr) output += buf.data();
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace ts::scans::test

// Under LeakSanitizer (asan preset): GDCM 3.0.21 leaks small buffers on its
// error paths (JPEG-LS header parsing of corrupt data, a failed
// ImageChangeTransferSyntax::Change). Those are the library's, not ours.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libgdcm\n"; }
