#include "core/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace ts {
namespace {

constexpr double kRedrawS = 0.2;

std::string clock(double s) {
  const auto whole = static_cast<long long>(std::llround(std::max(0.0, s)));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%lld:%02lld", whole / 60, whole % 60);
  return buf;
}

}  // namespace

Progress::Progress(std::string label, std::int64_t total)
    : Progress(std::move(label), total, isatty(2) != 0) {}

Progress::Progress(std::string label, std::int64_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled) {}

Progress::~Progress() {
  if (drawn_) std::fputs("\n", stderr);
}

std::string Progress::line(std::int64_t done, double elapsedS) const {
  std::string s = label_ + " " + std::to_string(done);
  if (total_ > 0) s += "/" + std::to_string(total_);
  s += " frames, " + clock(elapsedS) + " elapsed";
  if (total_ > 0 && done > 0)
    s += ", " + clock(elapsedS * static_cast<double>(total_ - done) / static_cast<double>(done)) + " left";
  return s;
}

void Progress::update(std::int64_t done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && std::chrono::duration<double>(now - lastDraw_).count() < kRedrawS && done != total_) return;
  lastDraw_ = now;
  drawn_ = true;
  const std::string l = line(done, std::chrono::duration<double>(now - start_).count());
  std::fprintf(stderr, "\r%s\033[K", l.c_str());
  std::fflush(stderr);
}

}  // namespace ts
