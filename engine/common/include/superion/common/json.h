#pragma once
// The one JSON detail the tools' hand-written JSON output needs: a string value, quoted and
// escaped (RFC 8259: quote, backslash and control characters; other bytes pass as UTF-8).
#include <cstdio>
#include <string>
#include <string_view>

namespace superion::json {

inline std::string quote(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char code[8];
          std::snprintf(code, sizeof code, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += code;
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

// A finite number as JSON, or null (JSON has no NaN or infinity).
inline std::string number(double value) {
  if (!(value == value) || value > 1.7e308 || value < -1.7e308) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

}  // namespace superion::json
