#pragma once
// The vision library's validate() methods name a key by its prefix and its own name
// ("detector.sift" + "max_features"); these adapters join the two and use the project's common
// checks (superion/common/config_check.h).
#include <string>
#include <string_view>

#include "superion/common/config_check.h"

namespace superion::vision::detail {

inline std::string key_name(std::string_view prefix, std::string_view key) { return config::key_path(prefix, key); }

// low <= value <= high
template <class T>
void require_in_range(std::string_view prefix, std::string_view key, T value, T low, T high) {
  config::require_in_range(config::key_path(prefix, key), value, low, high);
}

// low < value <= high
template <class T>
void require_above(std::string_view prefix, std::string_view key, T value, T low, T high) {
  config::require_above(config::key_path(prefix, key), value, low, high);
}

}  // namespace superion::vision::detail
