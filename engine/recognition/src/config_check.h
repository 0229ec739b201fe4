#pragma once
// The recognition library's validate() methods report bad values with the project's common
// checks (superion/common/config_check.h): std::invalid_argument naming the YAML key and range.
#include "superion/common/config_check.h"

namespace superion::recognition::detail {

using config::require;
using config::require_in_range;

// 0 < value <= high
inline void require_positive_up_to(std::string_view key, double value, double high) {
  config::require_above(key, value, 0.0, high);
}

}  // namespace superion::recognition::detail
