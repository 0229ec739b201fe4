#include "operator_guard.h"

#include <algorithm>

namespace superion::runtime {

bool CommandRateLimiter::admit(const std::string& issuer, GuardClock::time_point now) {
  auto it = buckets_.find(issuer);
  if (it == buckets_.end()) {
    if (buckets_.size() >= kMaxIssuers) {
      // Forget the issuer idle longest: a flood of invented issuers cannot grow the map.
      auto oldest = std::min_element(buckets_.begin(), buckets_.end(),
                                     [](const auto& a, const auto& b) { return a.second.last < b.second.last; });
      buckets_.erase(oldest);
    }
    it = buckets_.emplace(issuer, Bucket{rate_, now, 0}).first;
  }
  Bucket& b = it->second;
  const double elapsed = std::chrono::duration<double>(now - b.last).count();
  b.tokens = std::min(rate_, b.tokens + std::max(0.0, elapsed) * rate_);
  b.last = now;
  if (b.tokens >= 1.0) {
    b.tokens -= 1.0;
    return true;
  }
  ++b.dropped;
  return false;
}

std::optional<std::string> CommandRateLimiter::take_report() {
  std::string text;
  for (auto& [issuer, b] : buckets_) {
    if (b.dropped == 0) continue;
    text += (text.empty() ? "" : ", ") + std::to_string(b.dropped) + " dropped from '" + issuer + "'";
    b.dropped = 0;
  }
  if (text.empty()) return std::nullopt;
  return "command flood (more than the allowed rate): " + text;
}

void OperatorPresence::heard(const std::string& issuer, GuardClock::time_point now) {
  if (last_heard_.size() >= 256 && last_heard_.count(issuer) == 0) last_heard_.clear();  // bounded
  last_heard_[issuer] = now;
}

void OperatorPresence::engaged(const std::string& issuer) {
  if (timeout_.count() > 0) supervised_ = issuer;
}

std::optional<std::string> OperatorPresence::silent(GuardClock::time_point now) {
  if (!supervised_) return std::nullopt;
  const auto it = last_heard_.find(*supervised_);
  if (it == last_heard_.end()) return std::nullopt;  // never announced itself: not supervised
  if (now - it->second <= timeout_) return std::nullopt;
  auto issuer = std::move(supervised_);
  supervised_.reset();
  return issuer;
}

}  // namespace superion::runtime
