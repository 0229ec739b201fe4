#pragma once
// The servo's validate() methods report bad values with the project's common checks
// (superion/common/config_check.h): the key as written in a configuration file, the value and
// the allowed values in words.
#include "superion/common/config_check.h"

namespace superion::servo::detail {

using config::require;

}  // namespace superion::servo::detail
