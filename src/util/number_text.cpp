#include "util/number_text.hpp"

#include <cstdio>

namespace ecosim {

std::string number_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

}  // namespace ecosim
