#include "host/case/digest.hpp"

#include <cstdio>

namespace gbdvib {

std::string Fnv1a::hex() const {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", (unsigned long long)h_);
  return b;
}

std::string text_digest(const std::string& text) {
  Fnv1a h;
  h.add(text);
  return h.hex();
}

}  // namespace gbdvib
