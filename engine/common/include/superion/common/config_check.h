#pragma once
// How every validate() in the libraries reports a bad value: std::invalid_argument whose text
// names the key as written in a configuration file (with its prefix, e.g.
// "dat.detector.sift.max_features"), the value and the allowed range. One wording everywhere, so
// that an operator reads the same kind of message whichever library refused the file.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace superion::config {

// "prefix.key", or "key" when there is no prefix.
inline std::string key_path(std::string_view prefix, std::string_view key) {
  return prefix.empty() ? std::string{key} : std::string{prefix} + "." + std::string{key};
}

namespace detail {
template <class V, class L, class H>
[[noreturn]] void throw_out_of_range(std::string_view key, V value, char open, L low, H high) {
  std::ostringstream msg;
  msg << key << " = " << value << " is out of range " << open << low << ", " << high << "]";
  throw std::invalid_argument(msg.str());
}
template <class V>
bool finite(V value) {
  return std::isfinite(static_cast<double>(value));
}
}  // namespace detail

// low <= value <= high, and finite. Values and bounds may be of different arithmetic types.
template <class V, class L, class H>
void require_in_range(std::string_view key, V value, L low, H high) {
  const double v = static_cast<double>(value);
  if (detail::finite(value) && v >= static_cast<double>(low) && v <= static_cast<double>(high)) return;
  detail::throw_out_of_range(key, value, '[', low, high);
}

// low < value <= high, and finite (ranges open at the low end, e.g. strictly positive).
template <class V, class L, class H>
void require_above(std::string_view key, V value, L low, H high) {
  const double v = static_cast<double>(value);
  if (detail::finite(value) && v > static_cast<double>(low) && v <= static_cast<double>(high)) return;
  detail::throw_out_of_range(key, value, '(', low, high);
}

// A condition that is not a simple range; `message` says which key and why.
inline void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

// A condition on one value with the allowed set in words ("> 0", "one of 180, 360", ...).
inline void require(bool ok, std::string_view key, double value, std::string_view allowed) {
  if (ok) return;
  std::ostringstream msg;
  msg << key << " = " << value << ": allowed " << allowed;
  throw std::invalid_argument(msg.str());
}

}  // namespace superion::config
