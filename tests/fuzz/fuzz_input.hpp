#pragma once
// Splits a fuzz input into a selector byte and the rest, so one target can cover a family of parsers.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace ravon::fuzz {

struct SelectedInput {
  std::uint8_t selector = 0;
  std::string_view text;
};

inline SelectedInput select(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return {};
  return {data[0], std::string_view(reinterpret_cast<const char*>(data + 1), size - 1)};
}

// A broken invariant (not bad input) stops the fuzzer with a crash it records.
inline void require(bool holds, const char* what) {
  if (holds) return;
  std::fprintf(stderr, "invariant broken: %s\n", what);
  std::abort();
}

}  // namespace ravon::fuzz
