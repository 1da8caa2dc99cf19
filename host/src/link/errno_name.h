// Symbolic errno names for error messages ("EAFNOSUPPORT" says more than a number).
#pragma once

#include <string>

namespace sf::host {
std::string errno_name(int err);
}
