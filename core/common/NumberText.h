#pragma once
// Numbers in messages and help texts, as people write them: 0.1, 1e-08, 100, 3.4e+38.

#include <cstdio>
#include <string>

namespace mensura {

inline std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

} // namespace mensura
