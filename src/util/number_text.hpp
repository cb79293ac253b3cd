#pragma once
#include <string>

namespace ecosim {
// Shortest readable form of a number for messages: 2, 0.5, 1e-05, 183.815 (%.12g).
std::string number_text(double v);
}  // namespace ecosim
