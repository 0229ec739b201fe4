#pragma once
// The contract of a configuration parser: bad text is std::invalid_argument (naming the key) or a
// YAML error (a std::runtime_error carrying the line); anything else escaping the parser (an
// std::out_of_range, std::bad_alloc, std::length_error, a bad_variant_access...) is a bug the
// target reports by aborting.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <typeinfo>

namespace superion::fuzz {

template <class F>
void expect_clean_errors(F&& parse) {
  try {
    parse();
  } catch (const std::invalid_argument&) {
  } catch (const std::runtime_error&) {  // YAML::Exception and the parsers' own
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: parser threw an unexpected %s: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
}

}  // namespace superion::fuzz
