#pragma once
// Shared helpers for the scans tests: temp folders, the phantom written once
// per test process, small synthetic images, GDCM re-encoding.
#include <gdcmDataSet.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "scans/scan_image.hpp"

namespace ts::scans::test {

// A fresh folder under the build dir, removed at process exit.
std::filesystem::path tempDir(const std::string& name);

// The phantom written once per process (tempDir("phantom")).
const std::filesystem::path& phantomDir();

// The files directly in dir, sorted by path.
std::vector<std::filesystem::path> filesIn(const std::filesystem::path& dir);

// A small grey image with geometry: values[v] = f(i, j).
ScanImage syntheticSlice(unsigned columns, unsigned rows, const std::array<double, 3>& position,
                         const std::array<double, 3>& rowDir, const std::array<double, 3>& colDir,
                         int instance, const std::string& seriesUid = "1.2.3.4.1");

// A multi-frame 32-bit unsigned RT dose grid (modality RTDOSE, RT Dose
// Storage) of the given stored values and Dose Grid Scaling; values in Gy.
ScanImage rtDoseGrid(const std::vector<std::int64_t>& stored, double doseGridScaling, unsigned columns,
                     unsigned rows, unsigned frames);

// Re-encodes `in` into `out` with the given transfer syntax UID using
// gdcm::ImageChangeTransferSyntax (image codecs) or gdcm::Writer (deflate,
// implicit, big endian). Returns "" or the reason it failed.
std::string reencode(const std::filesystem::path& in, const std::filesystem::path& out,
                     const std::string& tsUid);

// Reads `path` with gdcm::Reader, lets `edit` change the data set, writes it
// back in place (explicit VR little endian). Returns false on failure.
bool editDataSet(const std::filesystem::path& path, const std::function<void(gdcm::DataSet&)>& edit);
// Puts one element with the given VR and raw value.
void putElement(gdcm::DataSet& ds, std::uint16_t group, std::uint16_t element, const char* vr,
                const std::string& bytes);
std::string u16s(std::initializer_list<unsigned> values);

std::vector<unsigned char> readBytes(const std::filesystem::path& p);
void writeBytes(const std::filesystem::path& p, const std::vector<unsigned char>& bytes);

// Runs a shell command, returns its exit status and combined output.
int runCommand(const std::string& command, std::string& output);

}  // namespace ts::scans::test
