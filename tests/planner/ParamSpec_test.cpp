// The strict reading of parameter texts (ParamSpec.h) and JIT*'s declared specs.
#include "jitstar/ParamSpec.h"

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "jitstar/JITstar.h"

namespace jitstar {
namespace {

/** canonicalParamValue's text, or "refused: " and its reason. */
std::string read(const ParamSpec& spec, const std::string& text) {
  try {
    return canonicalParamValue(spec, text);
  } catch (const std::invalid_argument& e) {
    return std::string("refused: ") + e.what();
  }
}

TEST(ParamSpec, IntegersAreDecimalDigitsWithAnOptionalSign) {
  const ParamSpec u = paramSpecOf<unsigned int>("n");
  EXPECT_EQ(read(u, "7"), "7");
  EXPECT_EQ(read(u, "+007"), "7");
  EXPECT_EQ(read(u, "-0"), "0");
  EXPECT_EQ(read(u, "4294967295"), "4294967295");
  EXPECT_EQ(read(u, "4294967296"), "refused: out of range");
  EXPECT_EQ(read(u, "-5"), "refused: out of range");
  EXPECT_EQ(read(u, "99999999999999999999"), "refused: out of range");
  for (const char* bad :
       {"", "+", "1e9", "1e308", "3.9", "5=6", " 7", "7 ", "0x10", "seven", "1,000"})
    EXPECT_EQ(read(u, bad), "refused: not a whole integer") << bad;
  const ParamSpec i = paramSpecOf<int>("i");
  EXPECT_EQ(read(i, "-2147483648"), "-2147483648");
  EXPECT_EQ(read(i, "2147483648"), "refused: out of range");
  const ParamSpec l = paramSpecOf<unsigned long>("l");
  EXPECT_EQ(read(l, "9223372036854775807"), "9223372036854775807");
  EXPECT_EQ(read(l, "9223372036854775808"), "refused: out of range");
}

TEST(ParamSpec, RealsAreFiniteDecimalNumbersInRange) {
  ParamSpec r = paramSpecOf<double>("r");
  EXPECT_EQ(read(r, "1.50"), "1.5");
  EXPECT_EQ(read(r, "+2."), "2");
  EXPECT_EQ(read(r, ".5"), "0.5");
  EXPECT_EQ(read(r, "-1e-3"), "-0.001");
  EXPECT_EQ(read(r, "1E308"), "1e+308");
  EXPECT_EQ(read(r, "0.1"), "0.1");  // the shortest text that reads back the same double
  EXPECT_EQ(read(r, "1e400"), "refused: beyond the range of a double");
  for (const char* bad : {"", ".", "e5", "1e", "1.5x", " 1", "inf", "nan", "0x1p3", "1,5"})
    EXPECT_EQ(read(r, bad), "refused: not a number") << bad;
  r.lo = 0.0L;
  r.loOpen = true;
  r.hi = 1.0L;
  EXPECT_EQ(read(r, "0"), "refused: out of range");
  EXPECT_EQ(read(r, "1"), "1");
  EXPECT_EQ(read(r, "1.0000001"), "refused: out of range");
}

TEST(ParamSpec, BooleansAreExactlyZeroOneTrueFalse) {
  const ParamSpec b = paramSpecOf<bool>("b");
  EXPECT_EQ(read(b, "1"), "1");
  EXPECT_EQ(read(b, "true"), "1");
  EXPECT_EQ(read(b, "0"), "0");
  EXPECT_EQ(read(b, "false"), "0");
  for (const char* bad : {"off", "on", "no", "yes", "0.0", "2", "True", "FALSE", "", " 1"})
    EXPECT_EQ(read(b, bad), "refused: not a boolean") << bad;
}

TEST(ParamSpec, RangesInWords) {
  ParamSpec s = paramSpecOf<unsigned int>("n");
  s.lo = 1.0L;
  EXPECT_EQ(describeParamRange(s), "an integer in [1, 4294967295]");
  s.special = "0: off";
  EXPECT_EQ(describeParamRange(s), "an integer in [1, 4294967295]; 0: off");
  ParamSpec r = paramSpecOf<double>("r");
  EXPECT_EQ(describeParamRange(r), "a number in (-inf, inf)");
  r.lo = 0.0L;
  r.loOpen = true;
  EXPECT_EQ(describeParamRange(r), "a number in (0, inf)");
  EXPECT_EQ(describeParamRange(paramSpecOf<bool>("b")), "0, 1, true or false");
  EXPECT_EQ(describeParamRange(paramSpecOf<long>("l")),
            "an integer in [-9223372036854775808, 9223372036854775807]");
}

std::shared_ptr<JITstar> planner() {
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  return std::make_shared<JITstar>(std::make_shared<ompl::base::SpaceInformation>(space));
}

TEST(ParamSpec, JitStarDeclaresASpecForEveryParameterOfItsKind) {
  const auto p = planner();
  std::vector<std::string> declared;
  p->params().getParamNames(declared);
  std::vector<std::string> specified;
  for (const auto& s : p->parameterSpecs()) specified.push_back(s.name);
  std::sort(specified.begin(), specified.end());
  EXPECT_EQ(specified, declared);
  for (const auto& s : p->parameterSpecs()) {
    const auto& param = *p->params().getParam(s.name);
    const bool isBool = dynamic_cast<const ompl::base::SpecificParam<bool>*>(&param) != nullptr;
    const bool isDouble = dynamic_cast<const ompl::base::SpecificParam<double>*>(&param) != nullptr;
    EXPECT_EQ(s.kind == ParamKind::Boolean, isBool) << s.name;
    EXPECT_EQ(s.kind == ParamKind::Real, isDouble) << s.name;
    // Each default is a valid value, read back as OMPL gives it.
    EXPECT_EQ(read(s, param.getValue()), param.getValue()) << s.name;
  }
}

/** The spec of one of JIT*'s parameters. */
ParamSpec jitSpec(const JITstar& p, const std::string& name) {
  for (const auto& s : p.parameterSpecs())
    if (s.name == name) return s;
  ADD_FAILURE() << name;
  return ParamSpec{};
}

TEST(ParamSpec, JitStarsRangesAreThoseItsSettersTake) {
  const auto p = planner();
  EXPECT_EQ(describeParamRange(jitSpec(*p, "batch_size")), "an integer in [1, 4294967295]");
  EXPECT_EQ(describeParamRange(jitSpec(*p, "ancestor_threshold")), "an integer in [0, 4294967295]");
  EXPECT_EQ(describeParamRange(jitSpec(*p, "rewire_factor")), "a number in (0, inf)");
  EXPECT_EQ(describeParamRange(jitSpec(*p, "alpha")), "a number in [0, 1]; 1: plain cost keys");
  EXPECT_EQ(describeParamRange(jitSpec(*p, "jit_sample_density")), "a number in [1, inf)");
  // The closed ends of every range are values the setters take.
  for (const auto& s : p->parameterSpecs()) {
    if (s.kind == ParamKind::Boolean || s.name == "seed") continue;
    std::vector<long double> ends;
    if (!s.loOpen) ends.push_back(s.lo);
    if (s.kind == ParamKind::Integer || std::isfinite(s.hi)) ends.push_back(s.hi);
    for (const long double end : ends) {
      const std::string text = s.kind == ParamKind::Integer
                                   ? std::to_string(static_cast<long long>(end))
                                   : std::to_string(static_cast<double>(end));
      EXPECT_TRUE(p->params().setParam(s.name, canonicalParamValue(s, text)))
          << s.name << "=" << text;
    }
  }
}

}  // namespace
}  // namespace jitstar
