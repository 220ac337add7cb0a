// The one digest of the program: 64-bit FNV-1a. Not cryptographic; it tells apart the states and
// case texts a user compares (state_digest, case_digest, restart_digest), nothing adversarial.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace gbdvib {

class Fnv1a {
 public:
  // Feeds n bytes; pieces fed one after another digest as their concatenation.
  void add(const void* data, std::size_t n) {
    const unsigned char* c = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ c[i]) * 1099511628211ull;
  }
  void add(const std::string& s) { add(s.data(), s.size()); }
  std::uint64_t value() const { return h_; }
  // The value as 16 lowercase hex digits.
  std::string hex() const;

 private:
  std::uint64_t h_ = 1469598103934665603ull;  // the FNV-1a 64-bit offset basis
};

// FNV-1a of a text, as 16 hex digits (the keys of case texts: case_digest, restart_digest).
std::string text_digest(const std::string& text);

}  // namespace gbdvib
