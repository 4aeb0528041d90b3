// A planner parameter's declared kind and hard range, and the strict reading of its text.
#pragma once

#include <algorithm>
#include <limits>
#include <string>
#include <type_traits>

namespace jitstar {

/** What a parameter's text must be. */
enum class ParamKind {
  Integer,  ///< decimal digits with an optional sign: no exponent, fraction or other text
  Real,     ///< a finite decimal number (digits, an optional fraction and exponent)
  Boolean,  ///< exactly 0, 1, true or false
};

/** One parameter: its name, kind and valid values. The range is closed ([lo, hi]) unless
 *  loOpen ((lo, hi]); an unbounded real range has hi = infinity (its values stay finite).
 *  Integer bounds are whole numbers within long long (exact in a long double). */
struct ParamSpec {
  std::string name;
  ParamKind kind{ParamKind::Real};
  long double lo{0.0L};
  long double hi{0.0L};
  bool loOpen{false};
  /** The meaning of special values ("0: batch_size"), or empty. */
  std::string special;
};

/** The spec of a parameter of C++ type T over the whole range of T (an integer type's
 *  limits, unsigned 64-bit ones up to the largest long long; every finite double, or
 *  float). */
template <typename T>
ParamSpec paramSpecOf(std::string name) {
  static_assert(std::is_arithmetic_v<T>, "a parameter is a number or a boolean");
  ParamSpec s;
  s.name = std::move(name);
  if constexpr (std::is_same_v<T, bool>) {
    s.kind = ParamKind::Boolean;
    s.hi = 1.0L;
  } else if constexpr (std::is_integral_v<T>) {
    s.kind = ParamKind::Integer;
    constexpr auto kMaxLongLong =
        static_cast<unsigned long long>(std::numeric_limits<long long>::max());
    s.lo = static_cast<long double>(static_cast<long long>(std::numeric_limits<T>::min()));
    s.hi = static_cast<long double>(std::min<unsigned long long>(
        static_cast<unsigned long long>(std::numeric_limits<T>::max()), kMaxLongLong));
  } else {
    s.kind = ParamKind::Real;
    s.lo = -std::numeric_limits<long double>::infinity();
    s.hi = std::numeric_limits<long double>::infinity();
    if constexpr (sizeof(T) < sizeof(double)) {  // a float: its finite values
      s.lo = -static_cast<long double>(std::numeric_limits<T>::max());
      s.hi = static_cast<long double>(std::numeric_limits<T>::max());
    }
  }
  return s;
}

/** The valid values in words: "an integer in [1, 4294967295]", "a number in (0, inf)",
 *  "0, 1, true or false", followed by "; " and the special values if there are any. */
std::string describeParamRange(const ParamSpec& spec);

/** The canonical text of a valid value: an integer's decimal digits ("+007" -> "7"), a
 *  real's shortest round-trip text ("1.50" -> "1.5"), "1" or "0" for a boolean. Throws
 *  std::invalid_argument saying what is wrong with the text (not the range: that is
 *  describeParamRange's) otherwise. */
std::string canonicalParamValue(const ParamSpec& spec, const std::string& text);

}  // namespace jitstar
