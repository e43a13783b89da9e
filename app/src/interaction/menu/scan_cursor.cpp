#include "app/interaction/scan_navigator.hpp"

namespace ts::interaction {

namespace {

Event event(double tS, const char* type) { return Event{tS, type, nlohmann::ordered_json::object()}; }

}  // namespace

ScanCursor::Outcome ScanCursor::openCategory(const std::string& category, double tS, EventList& events) {
  if (navigator_.count(category) == 0) {
    Event e = event(tS, "scan_none");
    e.fields["category"] = category;
    events.push_back(std::move(e));
    status_ = category + ": none";
    statusAt_ = tS;
    return Outcome::None;
  }
  category_ = category;
  return openEntry(0, /*isStep=*/false, tS, events) ? Outcome::Opened : Outcome::Unavailable;
}

void ScanCursor::step(int delta, double tS, EventList& events) {
  if (!category_) return;
  const std::size_t count = navigator_.count(*category_);
  const bool before = delta < 0 && index_ == 0;
  const bool after = delta > 0 && index_ + 1 >= count;
  if (delta == 0 || before || after) return;
  openEntry(delta < 0 ? index_ - 1 : index_ + 1, /*isStep=*/true, tS, events);
}

void ScanCursor::close(double tS, EventList& events) {
  if (category_) {
    navigator_.close();
    events.push_back(event(tS, "scan_closed"));
  }
  category_.reset();
  index_ = 0;
  shown_ = false;
}

ScanCursor::Effect ScanCursor::apply(const MenuItem& item, double tS, EventList& events) {
  switch (item.action) {
    case ItemAction::OpenCategory:
      return openCategory(item.category, tS, events) == Outcome::None ? Effect::Stay : Effect::EnterCategory;
    case ItemAction::Exit:
      close(tS, events);
      return Effect::Leave;
    case ItemAction::Previous:
      step(-1, tS, events);
      return Effect::Stay;
    case ItemAction::Next:
      step(+1, tS, events);
      return Effect::Stay;
    case ItemAction::Back:
      return Effect::Leave;
  }
  return Effect::Stay;
}

bool ScanCursor::openEntry(std::size_t index, bool isStep, double tS, EventList& events) {
  index_ = index;
  Result<std::string> opened = navigator_.open(*category_, index);
  if (!opened) {
    if (shown_) navigator_.close();
    shown_ = false;
    Event e = event(tS, "scan_unavailable");
    e.fields["category"] = *category_;
    e.fields["index"] = index;
    e.fields["reason"] = opened.message();
    events.push_back(std::move(e));
    status_ = *category_ + ": unavailable";
    statusAt_ = tS;
    return false;
  }
  shown_ = true;
  status_.clear();
  Event e = event(tS, isStep ? "scan_step" : "scan_opened");
  if (!isStep) {
    e.fields["category"] = *category_;
    e.fields["series"] = *opened;
  }
  e.fields["index"] = index;
  if (isStep) e.fields["series"] = *opened;
  events.push_back(std::move(e));
  return true;
}

}  // namespace ts::interaction
