#pragma once
/// \file Numbers and lists in messages and summaries. std-only on purpose: g++ 12 has no
/// <format>, and one snprintf is all the callers need, so libfmt would be a dependency of every
/// layer for three functions.
#include <string>
#include <vector>

namespace tmdfe {

/// `v` with `significant_digits` significant digits, as printf's "%.*g" writes it (and an
/// ostream at that precision in its default float format): 0.3, 1e+06, 2.5e-05.
std::string format_number(double v, int significant_digits = 6);

/// `v` as printf writes it with `printf_format`, one double conversion ("%+.2f", "%.3g").
std::string format_number(double v, const char* printf_format);

/// The items separated by `separator`: "a, b, c" ("" for none; an empty item adds nothing).
std::string join(const std::vector<std::string>& items, const std::string& separator = ", ");

}  // namespace tmdfe
