// The kinds and valid values of the planners' parameters (see include/jitstar/Planners.h):
// JIT*'s as it declares them, OMPL's from their ParamSet's types and range suggestions
// with our own ranges where a suggestion is narrower than values in use.
#include <ompl/base/GenericParam.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "jitstar/JITstar.h"
#include "jitstar/Planners.h"

namespace ob = ompl::base;

namespace jitstar {
namespace {

constexpr long double kInf = std::numeric_limits<long double>::infinity();

/** Our hard range of an OMPL parameter, by name, for every planner that declares it. */
struct OwnRange {
  const char* name;
  long double lo;
  long double hi;
  bool loOpen;
  const char* special;
};

// OMPL suggests ranges for GUIs, and some are narrower than values in use (range
// 0:10000, samples_per_batch 1:1000 in AIT*). These replace the suggestion.
const OwnRange kOwnRanges[] = {
    // A distance: the longest edge; 0 lets OMPL choose it from the space's extent.
    {"range", 0.0L, kInf, false, "0: automatic"},
    // Probabilities and fractions.
    {"goal_bias", 0.0L, 1.0L, false, ""},
    {"prune_threshold", 0.0L, 1.0L, false, ""},
    {"prune_threshold_as_fractional_cost_change", 0.0L, 1.0L, false, ""},
    {"rejection_variant_alpha", 0.0L, 1.0L, false, ""},
    // Factors.
    {"rewire_factor", 0.0L, kInf, true, ""},
    {"initial_inflation_factor", 1.0L, kInf, false, ""},
    // Counts, where 0 means nothing.
    {"samples_per_batch", 1.0L, kInf, false, ""},
    {"batch_size", 1.0L, kInf, false, ""},
    {"number_sampling_attempts", 1.0L, kInf, false, ""},
    {"ordering_batch_size", 1.0L, kInf, false, ""},
    {"set_max_num_goals", 1.0L, kInf, false, ""},
    {"max_num_goals", 1.0L, kInf, false, ""},
};

template <typename T>
bool holds(const ob::GenericParam& p) {
  return dynamic_cast<const ob::SpecificParam<T>*>(&p) != nullptr;
}

/** The kind and limits of the parameter's C++ type; none for types other than booleans,
 *  integers and floating-point numbers. */
std::optional<ParamSpec> typeSpec(const ob::GenericParam& p) {
  const std::string& n = p.getName();
  if (holds<bool>(p)) return paramSpecOf<bool>(n);
  if (holds<short>(p)) return paramSpecOf<short>(n);
  if (holds<unsigned short>(p)) return paramSpecOf<unsigned short>(n);
  if (holds<int>(p)) return paramSpecOf<int>(n);
  if (holds<unsigned int>(p)) return paramSpecOf<unsigned int>(n);
  if (holds<long>(p)) return paramSpecOf<long>(n);
  if (holds<unsigned long>(p)) return paramSpecOf<unsigned long>(n);
  if (holds<long long>(p)) return paramSpecOf<long long>(n);
  if (holds<unsigned long long>(p)) return paramSpecOf<unsigned long long>(n);
  if (holds<float>(p)) return paramSpecOf<float>(n);
  if (holds<double>(p)) return paramSpecOf<double>(n);
  if (holds<long double>(p)) return paramSpecOf<long double>(n);
  return std::nullopt;
}

/** A number of a range suggestion ("0.", "1e6"), the whole text. */
std::optional<long double> suggestedNumber(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const long double v = std::strtold(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

/** lo and hi of "lo:hi" or "lo:step:hi"; none for other suggestions ("0,1", empty). */
std::optional<std::pair<long double, long double>> suggestedRange(const std::string& s) {
  std::vector<std::string> parts{""};
  for (const char c : s) {
    if (c == ':') {
      parts.emplace_back();
    } else {
      parts.back() += c;
    }
  }
  if (parts.size() != 2 && parts.size() != 3) return std::nullopt;
  const auto lo = suggestedNumber(parts.front()), hi = suggestedNumber(parts.back());
  if (!lo || !hi || *lo > *hi) return std::nullopt;
  return std::make_pair(*lo, *hi);
}

/** An OMPL parameter's spec: its type's limits, within our range or OMPL's suggestion. */
std::optional<ParamSpec> omplSpec(const ob::GenericParam& p) {
  std::optional<ParamSpec> spec = typeSpec(p);
  if (!spec || spec->kind == ParamKind::Boolean) return spec;
  const auto own = std::find_if(std::begin(kOwnRanges), std::end(kOwnRanges),
                                [&](const OwnRange& r) { return r.name == p.getName(); });
  long double lo = -kInf, hi = kInf;
  if (own != std::end(kOwnRanges)) {
    lo = own->lo;
    hi = own->hi;
    spec->loOpen = own->loOpen;
    spec->special = own->special;
  } else if (const auto suggested = suggestedRange(p.getRangeSuggestion())) {
    lo = suggested->first;
    hi = suggested->second;
    if (spec->kind == ParamKind::Integer) {
      lo = std::ceil(lo);
      hi = std::floor(hi);
    }
  }
  spec->lo = std::max(spec->lo, lo);
  spec->hi = std::min(spec->hi, hi);
  return spec;
}

}  // namespace

std::vector<ParamSpec> plannerParamSpecs(const ob::Planner& planner) {
  std::vector<ParamSpec> specs;
  if (const auto* jit = dynamic_cast<const JITstar*>(&planner)) {
    specs = jit->parameterSpecs();
    std::sort(specs.begin(), specs.end(),
              [](const ParamSpec& a, const ParamSpec& b) { return a.name < b.name; });
    return specs;
  }
  for (const auto& [name, param] : planner.params().getParams()) {
    if (auto spec = omplSpec(*param)) specs.push_back(std::move(*spec));
  }
  return specs;
}

}  // namespace jitstar
