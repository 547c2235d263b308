#include "common/format.h"

#include <cstdio>

namespace tmdfe {

std::string format_number(double v, int significant_digits) {
  char buf[64];  // 17 digits (all a double has), sign, point and exponent need 24
  std::snprintf(buf, sizeof buf, "%.*g", significant_digits, v);
  return buf;
}

std::string format_number(double v, const char* printf_format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, printf_format, v);
  return buf;
}

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& item : items) {
    if (!out.empty()) out += separator;
    out += item;
  }
  return out;
}

}  // namespace tmdfe
