#pragma once
// A seeded, deterministic generator of hostile variants of a YAML file (scenario or map): deleted
// keys, wrong types, NaN/.inf/huge/zero/negative numbers, huge lists, deep nesting, unicode and
// control bytes, duplicate keys. Text-level on purpose: it also breaks the syntax, which a
// tree-level mutator could not, and it needs no YAML library of its own.

#include <cstdint>
#include <string>
#include <vector>

namespace vleader::fuzz {

/// splitmix64: the same sequence on every platform and standard library (std::mt19937 is, but the
/// standard distributions are not).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  /// Uniform in [0, n); 0 when n is 0.
  std::size_t below(std::size_t n);
  /// One element of a non-empty list.
  template <typename T>
  const T& pick(const std::vector<T>& items) {
    return items[below(items.size())];
  }

 private:
  std::uint64_t state_;
};

/// What one mutation did, for the failure message of a test.
struct Variant {
  std::string text;
  std::string what;  ///< e.g. "number at 312 -> .nan; duplicated line 7"
};

/// 1–3 mutations of `text`, chosen by `rng`.
Variant mutate(const std::string& text, Rng& rng);

}  // namespace vleader::fuzz
