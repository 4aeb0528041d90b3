// The strict reading of planner parameter texts (see include/jitstar/ParamSpec.h).
#include "jitstar/ParamSpec.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace jitstar {
namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

/** Skips digits from i; returns how many there were. */
std::size_t digits(const std::string& t, std::size_t& i) {
  const std::size_t start = i;
  while (i < t.size() && isDigit(t[i])) ++i;
  return i - start;
}

/** [+-]digits, nothing else. */
bool isIntegerText(const std::string& t) {
  std::size_t i = (!t.empty() && (t[0] == '+' || t[0] == '-')) ? 1 : 0;
  return digits(t, i) > 0 && i == t.size();
}

/** [+-](digits[.digits] | .digits)[(e|E)[+-]digits], nothing else: no hexadecimal, no
 *  inf or nan, no spaces. */
bool isRealText(const std::string& t) {
  std::size_t i = (!t.empty() && (t[0] == '+' || t[0] == '-')) ? 1 : 0;
  std::size_t mantissa = digits(t, i);
  if (i < t.size() && t[i] == '.') {
    ++i;
    mantissa += digits(t, i);
  }
  if (mantissa == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (digits(t, i) == 0) return false;
  }
  return i == t.size();
}

std::string shortest(double v) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

std::string bound(const ParamSpec& s, long double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (s.kind == ParamKind::Integer) return std::to_string(static_cast<long long>(v));
  return shortest(static_cast<double>(v));
}

bool inRange(const ParamSpec& s, long double v) {
  return (s.loOpen ? v > s.lo : v >= s.lo) && v <= s.hi;
}

[[noreturn]] void outOfRange() { throw std::invalid_argument("out of range"); }

}  // namespace

std::string describeParamRange(const ParamSpec& s) {
  std::string text;
  switch (s.kind) {
    case ParamKind::Boolean:
      text = "0, 1, true or false";
      break;
    case ParamKind::Integer:
    case ParamKind::Real:
      text = std::string(s.kind == ParamKind::Integer ? "an integer" : "a number") + " in " +
             (s.loOpen || std::isinf(s.lo) ? "(" : "[") + bound(s, s.lo) + ", " + bound(s, s.hi) +
             (std::isinf(s.hi) ? ")" : "]");
      break;
  }
  return s.special.empty() ? text : text + "; " + s.special;
}

std::string canonicalParamValue(const ParamSpec& s, const std::string& t) {
  switch (s.kind) {
    case ParamKind::Boolean:
      if (t == "1" || t == "true") return "1";
      if (t == "0" || t == "false") return "0";
      throw std::invalid_argument("not a boolean");
    case ParamKind::Integer: {
      if (!isIntegerText(t)) throw std::invalid_argument("not a whole integer");
      errno = 0;
      char* end = nullptr;
      const long long v = std::strtoll(t.c_str(), &end, 10);
      if (errno == ERANGE || !inRange(s, static_cast<long double>(v))) outOfRange();
      return std::to_string(v);
    }
    case ParamKind::Real: {
      if (!isRealText(t)) throw std::invalid_argument("not a number");
      const std::size_t sign = t[0] == '+' ? 1 : 0;  // from_chars takes no '+'
      double v = 0.0;
      const auto r = std::from_chars(t.data() + sign, t.data() + t.size(), v);
      if (r.ec == std::errc::result_out_of_range || !std::isfinite(v))
        throw std::invalid_argument("beyond the range of a double");
      if (r.ec != std::errc() || r.ptr != t.data() + t.size())
        throw std::invalid_argument("not a number");
      if (!inRange(s, v)) outOfRange();
      return shortest(v);
    }
  }
  throw std::invalid_argument("unknown kind");
}

}  // namespace jitstar
