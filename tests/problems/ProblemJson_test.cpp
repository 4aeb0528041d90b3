#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "jitstar/Problem.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

using jitstar::testing::TempDir;
using jitstar::testing::writeFile;
using nlohmann::json;

void expectSameProblem(const Problem& a, const Problem& b) {
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.bounds, b.bounds);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.goal, b.goal);
  EXPECT_EQ(a.resolution, b.resolution);
  EXPECT_EQ(a.optimalCost, b.optimalCost);
  ASSERT_EQ(a.boxes.size(), b.boxes.size());
  for (std::size_t k = 0; k < a.boxes.size(); ++k) {
    EXPECT_EQ(a.boxes[k].center, b.boxes[k].center);
    EXPECT_EQ(a.boxes[k].widths, b.boxes[k].widths);
  }
}

/** A valid custom problem in R^2 with one box. */
json validJson() {
  return json::parse(R"({
    "type": "custom",
    "bounds": [[-1, 1], [-1, 1]],
    "start": [-0.5, 0],
    "goal": [0.5, 0],
    "boxes": [{"center": [0, 0], "widths": [0.2, 0.2]}],
    "resolution": 0.001
  })");
}

/** Asserts problemFromJson rejects j with a message containing every needle. */
void expectRejected(const json& j, std::initializer_list<std::string> needles) {
  try {
    problemFromJson(j);
    ADD_FAILURE() << "accepted: " << j.dump();
  } catch (const ProblemError& e) {
    const std::string what = e.what();
    for (const auto& needle : needles) {
      EXPECT_NE(what.find(needle), std::string::npos)
          << "message '" << what << "' lacks '" << needle << "' for " << j.dump();
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what() << " for " << j.dump();
  }
}

json modified(const std::function<void(json&)>& change) {
  json j = validJson();
  change(j);
  return j;
}

TEST(ProblemJson, RoundTripsGeneratedProblemsExactly) {
  for (const Problem& p : {makeNarrowPassage(4), makeNarrowPassage(16), makeRandomRectangles(8, 3),
                           makeRandomRectangles(4, 99, true)}) {
    const json j = toJson(p);
    expectSameProblem(problemFromJson(j), p);
    // Through text too: doubles print with round-trip precision.
    expectSameProblem(problemFromJson(json::parse(j.dump())), p);
  }
}

TEST(ProblemJson, HasTheDocumentedFields) {
  const json np = toJson(makeNarrowPassage(4));
  EXPECT_EQ(np["type"], "np");
  EXPECT_FALSE(np.contains("seed"));
  EXPECT_EQ(np["bounds"].size(), 4u);
  EXPECT_EQ(np["bounds"][0], json::array({-0.5, 0.5}));
  EXPECT_EQ(np["boxes"].size(), 2u);
  EXPECT_TRUE(np["boxes"][0].contains("center"));
  EXPECT_TRUE(np["boxes"][0].contains("widths"));
  EXPECT_EQ(np["resolution"], 5e-6);
  EXPECT_NEAR(np["optimal_cost"].get<double>(), 0.423607, 1e-6);

  const json rr = toJson(makeRandomRectangles(4, 5));
  EXPECT_EQ(rr["type"], "rr");
  EXPECT_EQ(rr["seed"], 5u);
  EXPECT_FALSE(rr.contains("optimal_cost"));
}

TEST(ProblemJson, AcceptsMinimalCustomProblem) {
  const Problem p = problemFromJson(validJson());
  EXPECT_EQ(p.type, "custom");
  EXPECT_EQ(p.dimension(), 2u);
  EXPECT_FALSE(p.seed);
  json noType = validJson();
  noType.erase("type");
  EXPECT_EQ(problemFromJson(noType).type, "custom");
  json noBoxes = validJson();
  noBoxes["boxes"] = json::array();
  EXPECT_TRUE(problemFromJson(noBoxes).boxes.empty());
}

TEST(ProblemJson, RejectsNonObject) {
  expectRejected(json::array(), {"object"});
  expectRejected(json(3), {"object"});
}

TEST(ProblemJson, RejectsMissingFields) {
  for (const char* field : {"bounds", "start", "goal", "boxes", "resolution"}) {
    expectRejected(modified([&](json& j) { j.erase(field); }), {"missing", field});
  }
  expectRejected(modified([](json& j) { j["boxes"][0].erase("center"); }), {"boxes[0]", "center"});
  expectRejected(modified([](json& j) { j["boxes"][0].erase("widths"); }), {"boxes[0]", "widths"});
}

TEST(ProblemJson, RejectsWrongTypes) {
  expectRejected(modified([](json& j) { j["type"] = 3; }), {"type", "string"});
  expectRejected(modified([](json& j) { j["bounds"] = "big"; }), {"bounds"});
  expectRejected(modified([](json& j) { j["bounds"][1] = json::array({0.0}); }), {"bounds[1]"});
  expectRejected(modified([](json& j) { j["bounds"][1] = 1.0; }), {"bounds[1]"});
  expectRejected(modified([](json& j) { j["bounds"][0][1] = "1"; }), {"bounds[0][1]", "number"});
  expectRejected(modified([](json& j) { j["start"] = 0.0; }), {"start", "array"});
  expectRejected(modified([](json& j) { j["goal"][1] = true; }), {"goal[1]", "number"});
  expectRejected(modified([](json& j) { j["goal"][0] = nullptr; }), {"goal[0]", "number"});
  expectRejected(modified([](json& j) { j["boxes"] = json::object(); }), {"boxes", "array"});
  expectRejected(modified([](json& j) {
                   j["boxes"][0] = json::array({1, 2});
                 }),
                 {"boxes[0]", "object"});
  expectRejected(modified([](json& j) { j["boxes"][0]["widths"] = "wide"; }), {"boxes[0].widths"});
  expectRejected(modified([](json& j) { j["resolution"] = "fine"; }), {"resolution", "number"});
  expectRejected(modified([](json& j) { j["seed"] = -1; }), {"seed", "non-negative integer"});
  expectRejected(modified([](json& j) { j["seed"] = 1.5; }), {"seed"});
  expectRejected(modified([](json& j) { j["seed"] = "1"; }), {"seed"});
  expectRejected(modified([](json& j) { j["optimal_cost"] = "0.4"; }), {"optimal_cost"});
}

TEST(ProblemJson, AcceptsSeedAndOptimalCost) {
  const Problem p = problemFromJson(modified([](json& j) {
    j["seed"] = 18446744073709551615ull;
    j["optimal_cost"] = 1.0;
  }));
  EXPECT_EQ(p.seed, 18446744073709551615ull);
  EXPECT_EQ(p.optimalCost, 1.0);
  expectRejected(modified([](json& j) { j["optimal_cost"] = -1.0; }), {"optimal_cost"});
}

TEST(ProblemJson, RejectsDimensionMismatches) {
  expectRejected(modified([](json& j) {
                   j["start"] = json::array({0.1, 0.0, 0.0});
                 }),
                 {"start", "3", "expected 2"});
  expectRejected(modified([](json& j) { j["goal"] = json::array({0.5}); }), {"goal", "1"});
  expectRejected(modified([](json& j) { j["boxes"][0]["center"] = json::array({0.0}); }),
                 {"boxes[0].center"});
  expectRejected(modified([](json& j) {
                   j["boxes"][0]["widths"] = json::array({0.1, 0.1, 0.1});
                 }),
                 {"boxes[0].widths"});
}

TEST(ProblemJson, RejectsDimensionBelowTwo) {
  expectRejected(modified([](json& j) {
                   j["bounds"] = json::array({json::array({-1, 1})});
                   j["start"] = json::array({0.0});
                   j["goal"] = json::array({0.5});
                   j["boxes"] = json::array();
                 }),
                 {"bounds", "at least 2"});
  expectRejected(modified([](json& j) { j["bounds"] = json::array(); }), {"bounds"});
}

TEST(ProblemJson, RejectsNonFiniteNumbers) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // JSON text cannot hold NaN, but a json value built in memory can, and strings can
  // spell it.
  expectRejected(modified([&](json& j) { j["start"][0] = nan; }), {"start[0]", "finite"});
  expectRejected(modified([&](json& j) { j["goal"][1] = inf; }), {"goal[1]", "finite"});
  expectRejected(modified([&](json& j) { j["bounds"][0][0] = -inf; }), {"bounds[0][0]"});
  expectRejected(modified([&](json& j) { j["boxes"][0]["center"][0] = nan; }),
                 {"boxes[0].center[0]"});
  expectRejected(modified([&](json& j) { j["resolution"] = nan; }), {"resolution"});
  expectRejected(modified([](json& j) { j["start"][0] = "NaN"; }), {"start[0]", "NaN"});
}

TEST(ProblemJson, RejectsEmptyOrInvertedBounds) {
  expectRejected(modified([](json& j) {
                   j["bounds"][1] = json::array({1, -1});
                 }),
                 {"bounds[1]", "below"});
  expectRejected(modified([](json& j) {
                   j["bounds"][0] = json::array({0.5, 0.5});
                 }),
                 {"bounds[0]"});
}

TEST(ProblemJson, RejectsNonPositiveWidthsAndResolution) {
  expectRejected(modified([](json& j) { j["boxes"][0]["widths"][1] = 0.0; }),
                 {"boxes[0].widths[1]", "positive"});
  expectRejected(modified([](json& j) { j["boxes"][0]["widths"][0] = -0.1; }),
                 {"boxes[0].widths[0]", "positive"});
  expectRejected(modified([](json& j) { j["resolution"] = 0.0; }), {"resolution"});
  expectRejected(modified([](json& j) { j["resolution"] = -1e-3; }), {"resolution"});
}

TEST(ProblemJson, RejectsStartOrGoalOutOfBoundsOrInCollision) {
  expectRejected(modified([](json& j) { j["start"][0] = -1.5; }), {"start[0]", "outside bounds"});
  expectRejected(modified([](json& j) { j["goal"][1] = 1.01; }), {"goal[1]", "outside bounds"});
  expectRejected(modified([](json& j) {
                   j["start"] = json::array({0.05, 0.05});
                 }),
                 {"start", "boxes[0]"});
  expectRejected(modified([](json& j) {
                   j["goal"] = json::array({0.1, -0.1});
                 }),  // on a corner
                 {"goal", "boxes[0]"});
}

TEST(ProblemJson, RejectsBoundsWhoseWidthOverflowsOrIsDenormal) {
  // The width of [-1e308, 1.7e308] is inf: OMPL ran to the timeout with 0 samples.
  expectRejected(modified([](json& j) {
                   j["bounds"][0] = json::array({-1e308, 1.7e308});
                 }),
                 {"bounds[0]", "+-1e+09"});
  expectRejected(modified([](json& j) {
                   j["bounds"][1] = json::array({-1e10, 1});
                 }),
                 {"bounds[1]", "exceeds the limit"});
  // A denormal width reached an OMPL error (exit 1).
  expectRejected(modified([](json& j) {
                   j["bounds"][1] = json::array({0.0, 4.9e-320});
                   j["start"][1] = 0.0;
                   j["goal"][1] = 0.0;
                   j["boxes"] = json::array();
                 }),
                 {"bounds[1]", "width", "below the limit 1e-09"});
  EXPECT_NO_THROW(problemFromJson(modified([](json& j) {
    j["bounds"][0] = json::array({-1e9, 1e9});
  })));
}

TEST(ProblemJson, RejectsAnUnknownType) {
  expectRejected(modified([](json& j) { j["type"] = "nq"; }),
                 {"type", "unknown problem type 'nq'", "custom"});
  // The name reaches the message escaped.
  expectRejected(modified([](json& j) { j["type"] = "\x1b[31mred"; }), {"'\\x1b[31mred'"});
  for (const char* type : {"np", "rr", "rr-pdt", "custom"}) {
    EXPECT_EQ(problemFromJson(modified([&](json& j) { j["type"] = type; })).type, type);
  }
}

TEST(ProblemJson, CapsTheDimensionLikeTheGenerators) {
  // R^10000 took 31 s and 2.3 GB under a 0.2 s limit; the generators stop at 1000.
  json j = validJson();
  j["bounds"] = json::array();
  for (int d = 0; d < 1001; ++d) j["bounds"].push_back(json::array({-1, 1}));
  expectRejected(j, {"bounds", "between 2 and 1000", "1001"});
  EXPECT_THROW(makeNarrowPassage(1001), ProblemError);
  EXPECT_EQ(makeNarrowPassage(1000).dimension(), 1000u);
}

TEST(ProblemValidate, NamesTheFieldForHandBuiltProblems) {
  Problem p = makeNarrowPassage(4);
  p.start.pop_back();
  try {
    p.validate();
    FAIL();
  } catch (const ProblemError& e) {
    EXPECT_NE(std::string(e.what()).find("start"), std::string::npos);
  }
  Problem q = makeNarrowPassage(4);
  q.goal = {0.0, 0.0, 0.0, 0.0};  // inside the wall
  EXPECT_THROW(q.validate(), ProblemError);
  EXPECT_THROW(makeSetup(q), ProblemError);
}

TEST(ProblemFile, SavesAndLoads) {
  TempDir dir;
  const std::string path = dir.file("rr.json");
  const Problem p = makeRandomRectangles(8, 11);
  saveProblem(p, path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  expectSameProblem(loadProblem(path), p);
}

TEST(ProblemFile, ReportsMissingFileWithPath) {
  TempDir dir;
  const std::string path = dir.file("does-not-exist.json");
  try {
    loadProblem(path);
    FAIL();
  } catch (const ProblemError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("cannot open"), std::string::npos) << what;
  }
}

TEST(ProblemFile, RefusesDevicesFifosAndOversizedFiles) {
  TempDir dir;
  const auto message = [](const std::string& path) {
    try {
      loadProblem(path);
    } catch (const ProblemError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // /dev/zero was read without end.
  EXPECT_NE(message("/dev/zero").find("problem file '/dev/zero' is a device"), std::string::npos);
  const std::string fifo = dir.file("fifo.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(message(fifo).find("is a FIFO, not a regular file"), std::string::npos);
  const std::string big = dir.file("big.json");
  { std::ofstream(big) << ' '; }
  std::filesystem::resize_file(big, kMaxProblemFileBytes + 1);
  EXPECT_NE(message(big).find("larger than the limit"), std::string::npos) << message(big);
}

TEST(ProblemFile, ReportsSyntaxErrorWithPath) {
  TempDir dir;
  const std::string path = dir.file("broken.json");
  writeFile(path, "{\"bounds\": [[-1, 1], [-1, 1]],\n \"start\": [0, 0");
  try {
    loadProblem(path);
    FAIL();
  } catch (const ProblemError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("not valid JSON"), std::string::npos) << what;
    EXPECT_NE(what.find("line 2"), std::string::npos) << what;
  }
}

TEST(ProblemFile, ReportsNumberTooLargeForADouble) {
  TempDir dir;
  const std::string path = dir.file("huge.json");
  writeFile(path, R"({"bounds": [[-1, 1], [-1, 1e999]], "start": [-0.5, 0],
    "goal": [0.5, 0], "boxes": [], "resolution": 0.001})");
  try {
    loadProblem(path);
    FAIL();
  } catch (const ProblemError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("1e999"), std::string::npos) << what;
  }
}

TEST(ProblemFile, ReportsInvalidContentWithPathAndField) {
  TempDir dir;
  const std::string path = dir.file("incomplete.json");
  json j = validJson();
  j.erase("goal");
  writeFile(path, j.dump());
  try {
    loadProblem(path);
    FAIL();
  } catch (const ProblemError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("'goal'"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace jitstar
