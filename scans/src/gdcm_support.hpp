#pragma once
// Small GDCM helpers shared by the reader, the catalogue and the phantom writer.
#include <gdcmDataSet.h>
#include <gdcmTag.h>

#include <optional>
#include <string>
#include <vector>

namespace ts::scans::detail {

// Silences GDCM's stderr warnings/errors/debug once per process: every
// failure is reported through Result instead.
void quietGdcm();

// Value of an element as text, trailing spaces/NULs trimmed; "" when absent.
std::string stringValue(const gdcm::DataSet& ds, const gdcm::Tag& tag);
// A string read from a file, fit to quote in a one-line message: control
// characters (a line break, ESC of ISO 2022, ...) become '?'.
std::string printable(std::string text);
// Backslash-separated decimal values (DS/IS); empty when absent or unparsable.
std::vector<double> numberValues(const gdcm::DataSet& ds, const gdcm::Tag& tag);
std::optional<double> firstNumber(const gdcm::DataSet& ds, const gdcm::Tag& tag);
// Raw bytes of an element (host byte order as GDCM holds it).
std::optional<std::vector<unsigned char>> rawBytes(const gdcm::DataSet& ds, const gdcm::Tag& tag);

}  // namespace ts::scans::detail
