#include "gdcm_support.hpp"

#include <gdcmByteValue.h>
#include <gdcmDataElement.h>
#include <gdcmTrace.h>

#include <charconv>
#include <cstdlib>
#include <mutex>
#include <sstream>

namespace ts::scans::detail {

void quietGdcm() {
  static std::once_flag once;
  std::call_once(once, [] {
    gdcm::Trace::SetWarning(false);
    gdcm::Trace::SetError(false);
    gdcm::Trace::SetDebug(false);
    // Belt and braces: anything GDCM still prints goes nowhere.
    static std::ostringstream sink;
    gdcm::Trace::SetStream(sink);
    gdcm::Trace::SetWarningStream(sink);
    gdcm::Trace::SetErrorStream(sink);
    gdcm::Trace::SetDebugStream(sink);
  });
}

std::string stringValue(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
  if (!ds.FindDataElement(tag)) return {};
  const gdcm::DataElement& de = ds.GetDataElement(tag);
  const gdcm::ByteValue* bv = de.GetByteValue();
  if (bv == nullptr || bv->GetPointer() == nullptr) return {};
  std::string s(bv->GetPointer(), bv->GetLength());
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && s[b] == ' ') ++b;
  return s.substr(b);
}

std::string printable(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == '\x7f') c = '?';
  return text;
}

std::vector<double> numberValues(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
  const std::string s = stringValue(ds, tag);
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= s.size() && !s.empty()) {
    const std::size_t end = s.find('\\', start);
    std::string part = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
    while (!part.empty() && part.front() == ' ') part.erase(part.begin());
    while (!part.empty() && (part.back() == ' ' || part.back() == '\0')) part.pop_back();
    if (!part.empty() && part.front() == '+') part.erase(part.begin());
    double v = 0.0;
    const auto r = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || r.ec != std::errc() || r.ptr != part.data() + part.size()) return {};
    out.push_back(v);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

std::optional<double> firstNumber(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
  const auto v = numberValues(ds, tag);
  if (v.empty()) return std::nullopt;
  return v.front();
}

std::optional<std::vector<unsigned char>> rawBytes(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
  if (!ds.FindDataElement(tag)) return std::nullopt;
  const gdcm::ByteValue* bv = ds.GetDataElement(tag).GetByteValue();
  if (bv == nullptr || bv->GetPointer() == nullptr) return std::nullopt;
  const auto* p = reinterpret_cast<const unsigned char*>(bv->GetPointer());
  return std::vector<unsigned char>(p, p + bv->GetLength());
}

}  // namespace ts::scans::detail
