#pragma once
// A small JSON reader for the evaluators' own output (superion-eval plot-success reads what
// `superion-eval track --json` wrote). superion/common/json.h only writes. RFC 8259 values:
// objects (member order kept, a repeated key: the first wins in find()), arrays, strings (escapes
// incl. \uXXXX as UTF-8; surrogate pairs joined), numbers, true, false, null. Nesting is bounded.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "superion/common/result.h"

namespace superion::eval::json {

class Value {
 public:
  enum class Type { null, boolean, number, string, array, object };

  Value() = default;
  static Value make_bool(bool b);
  static Value make_number(double n);
  static Value make_string(std::string s);
  static Value make_array(std::vector<Value> items);
  static Value make_object(std::vector<std::pair<std::string, Value>> members);

  [[nodiscard]] Type type() const { return type_; }
  [[nodiscard]] bool is_null() const { return type_ == Type::null; }
  [[nodiscard]] bool is_bool() const { return type_ == Type::boolean; }
  [[nodiscard]] bool is_number() const { return type_ == Type::number; }
  [[nodiscard]] bool is_string() const { return type_ == Type::string; }
  [[nodiscard]] bool is_array() const { return type_ == Type::array; }
  [[nodiscard]] bool is_object() const { return type_ == Type::object; }

  [[nodiscard]] bool as_bool() const { return bool_; }
  [[nodiscard]] double as_number() const { return number_; }
  [[nodiscard]] const std::string& as_string() const { return string_; }
  [[nodiscard]] const std::vector<Value>& items() const { return items_; }                       // array
  [[nodiscard]] const std::vector<std::pair<std::string, Value>>& members() const { return members_; }  // object

  // The member `key` of an object; nullptr when absent or when this is not an object.
  [[nodiscard]] const Value* find(std::string_view key) const;

 private:
  Type type_ = Type::null;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<Value> items_;
  std::vector<std::pair<std::string, Value>> members_;
};

// One JSON value (surrounding white space allowed, nothing else after it). The error names the
// line and column of the problem.
Result<Value> parse(std::string_view text);

}  // namespace superion::eval::json
