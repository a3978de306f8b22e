#pragma once
// Numbers in messages: four significant digits, as a reader compares them.
#include <cstdio>
#include <string>

namespace spreadsim {

inline std::string format_number(double value, const char* unit = "") {
  char text[48];
  std::snprintf(text, sizeof text, "%.4g%s%s", value, *unit ? " " : "", unit);
  return text;
}

}  // namespace spreadsim
