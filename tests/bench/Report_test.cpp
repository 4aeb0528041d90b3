// KPI rows, tables and the OMPL log of hand-made run records.
#include "bench/report/Report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>

#include "bench/report/OmplLog.h"
#include "support/CliRunner.h"

namespace jitstar::bench {
namespace {

RunRecord record(const std::string& planner, std::size_t run, bool solved, double t, double ci,
                 double cf) {
  RunRecord r;
  r.problem = "np4";
  r.planner = planner;
  r.run = run;
  r.seed = static_cast<std::uint32_t>(run + 1);
  r.timeLimit = 0.3;
  r.elapsed = 0.3;
  r.status = solved ? "Exact solution" : "Timeout";
  r.exact = solved;
  if (solved) {
    r.initialTime = t;
    r.initialCost = ci;
    r.finalCost = cf;
    r.costHistory = {{t, ci}, {0.29, cf}};
  }
  r.stateChecks = 100 + run;
  return r;
}

std::vector<RunRecord> sample() {
  std::vector<RunRecord> v;
  // A: 3 of 4 solved; B: all solved, slower, cheaper at the end.
  v.push_back(record("A", 0, true, 0.01, 2.0, 1.0));
  v.push_back(record("A", 1, true, 0.03, 1.5, 0.9));
  v.push_back(record("A", 2, false, 0, 0, 0));
  v.push_back(record("A", 3, true, 0.02, 1.8, 0.8));
  v.push_back(record("JITstar", 0, true, 0.05, 1.2, 0.5));
  v.push_back(record("JITstar", 1, true, 0.04, 1.1, 0.6));
  v.push_back(record("JITstar", 2, true, 0.06, 1.0, 0.7));
  v.push_back(record("JITstar", 3, true, 0.07, 1.3, 0.4));
  return v;
}

TEST(BenchReport, KpiRowsUseUnaveragedMediansAndCountFailuresAsInfinite) {
  const auto rows = kpiRows(sample(), {"np4"}, {"A", "JITstar"});
  ASSERT_EQ(rows.size(), 2u);
  const KpiRow& a = rows[0];
  EXPECT_EQ(a.runs, 4u);
  EXPECT_EQ(a.successes, 3u);
  // Sorted t_init of A: 0.01, 0.02, 0.03, inf; median index ceil(0.5 * 3) = 2.
  EXPECT_DOUBLE_EQ(a.tInit.median, 0.03);
  EXPECT_DOUBLE_EQ(a.tInit.min, 0.01);
  EXPECT_TRUE(std::isinf(a.tInit.max));
  EXPECT_DOUBLE_EQ(rows[1].cFinal.median, 0.6);  // 0.4 0.5 0.6 0.7 -> index 2
  const std::string csv = kpiCsv(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "problem,planner,runs,success_rate,t_init_median,t_init_min,t_init_max,"
            "c_init_median,c_init_min,c_init_max,c_final_median,c_final_min,c_final_max");
  EXPECT_NE(csv.find("np4,A,4,0.75,0.03,0.01,inf,"), std::string::npos) << csv;
}

TEST(BenchReport, MarkdownMarksTheBestAndReportsJitImprovement) {
  const auto rows = kpiRows(sample(), {"np4"}, {"A", "JITstar"});
  const std::string md = kpiMarkdown(rows, {"np4"});
  EXPECT_NE(md.find("| A | 3/4 | **0.03**"), std::string::npos) << md;
  EXPECT_NE(md.find("| JITstar | **4/4** | 0.06"), std::string::npos) << md;
  // t_init: (0.03 - 0.06) / 0.03 = -100 %; c_final: A sorted 0.8 0.9 1 inf, median 1:
  // (1 - 0.6) / 1 = +40 %.
  EXPECT_NE(md.find("-100.0 % (vs A)"), std::string::npos) << md;
  EXPECT_NE(md.find("np4 | -100.0 % (vs A) | +40.0 % (vs A) | +40.0 % (vs A) |"), std::string::npos)
      << md;
}

TEST(BenchReport, CurvesHaveMediansBandsAndSuccess) {
  const auto j = curvesJson(sample(), "np4", {"A", "JITstar"}, 0.001);
  const auto& times = j.at("times");
  ASSERT_GT(times.size(), 10u);
  const auto& a = j.at("planners").at("A");
  EXPECT_EQ(a.at("runs"), 4);
  // At the end A has solved 3 of 4 runs; before any solution its median cost is null.
  EXPECT_DOUBLE_EQ(a.at("success").back().get<double>(), 0.75);
  EXPECT_TRUE(a.at("median").front().is_null());
  EXPECT_LE(a.at("success_lower").back().get<double>(), 0.75);
  EXPECT_GE(a.at("success_upper").back().get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(j.at("planners").at("JITstar").at("median").back().get<double>(), 0.6);
}

TEST(BenchReport, OmplLogReadsBack) {
  const auto records = sample();
  const std::string log = omplLog("np4", records, {"A", "JITstar"}, "testhost");
  const OmplLogData d = parseOmplLog(log);
  EXPECT_EQ(d.experiment, "np4");
  EXPECT_DOUBLE_EQ(d.timeLimit, 0.3);
  EXPECT_EQ(d.runsPerPlanner, 4u);
  ASSERT_EQ(d.planners.size(), 2u);
  EXPECT_EQ(d.planners[0].name, "geometric_A");
  ASSERT_EQ(d.planners[0].runs.size(), 4u);
  const auto& props = d.planners[0].properties;
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(props.begin(), props.end(), name) - props.begin());
  };
  ASSERT_LT(column("solved BOOLEAN"), props.size());
  EXPECT_EQ(d.planners[0].runs[2][column("solved BOOLEAN")], "0");
  EXPECT_EQ(d.planners[0].runs[2][column("best cost REAL")], "");  // no solution: empty
  EXPECT_EQ(d.planners[1].runs[3][column("best cost REAL")], "0.4");
  EXPECT_EQ(d.planners[1].runs[0][column("time to first solution REAL")], "0.05");
  ASSERT_EQ(d.planners[1].progress.size(), 4u);
  ASSERT_EQ(d.planners[1].progress[0].size(), 2u);
  EXPECT_EQ(d.planners[1].progressProperties[0], "best cost REAL");
  EXPECT_EQ(d.planners[1].progress[0][1][0], "0.5");
  EXPECT_TRUE(d.planners[0].progress[2].empty());
  // Truncated or garbled logs are errors, not crashes.
  EXPECT_THROW(parseOmplLog(log.substr(0, log.size() / 2)), BenchError);
  EXPECT_THROW(parseOmplLog("Experiment x\nnonsense\n"), BenchError);
}

TEST(BenchReport, OmplBenchmarkStatisticsReadsTheLog) {
  const char* tool = "/usr/bin/ompl_benchmark_statistics";
  if (!std::filesystem::exists(tool)) GTEST_SKIP() << "ompl-demos is not installed";
  testing::TempDir dir;
  auto records = sample();
  for (auto& r : records) r.params = {{"batch_size", "7"}, {"seed", std::to_string(r.seed)}};
  testing::writeFile(dir.file("np4.log"), omplLog("np4", records, {"A", "JITstar"}, "h"));
  const std::string cmd = std::string(tool) + " " + dir.file("np4.log") + " -d " +
                          dir.file("np4.db") + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_GT(std::filesystem::file_size(dir.file("np4.db")), 0u);
  // The planners' parameters are their configurations' settings (the seed is per run).
  const std::string query = "sqlite3 " + dir.file("np4.db") +
                            " 'SELECT settings FROM plannerConfigs' >" + dir.file("q") + " 2>&1";
  if (std::system("command -v sqlite3 >/dev/null 2>&1") == 0) {
    ASSERT_EQ(std::system(query.c_str()), 0);
    const std::string settings = testing::readFile(dir.file("q"));
    EXPECT_NE(settings.find("batch_size = 7"), std::string::npos) << settings;
    EXPECT_EQ(settings.find("seed"), std::string::npos) << settings;
  }
}

TEST(BenchReport, MediansWithinARelativeBillionthTie) {
  // B's final cost differs from A's by 1.5e-15: neither wins; JIT*'s gain over it is none.
  std::vector<RunRecord> v;
  v.push_back(record("A", 0, true, 0.01, 3.46, 3.46));
  v.push_back(record("B", 0, true, 0.02, 3.46 + 1.5e-15, 3.46 + 1.5e-15));
  v.push_back(record("JITstar", 0, true, 0.03, 3.46 + 1.5e-15, 3.46 + 1.5e-15));
  const auto rows = kpiRows(v, {"np4"}, {"A", "B", "JITstar"});
  const std::string md = kpiMarkdown(rows, {"np4"});
  EXPECT_NE(md.find("| A | **1/1** | **0.01** [0.01, 0.01] | **3.46**"), std::string::npos) << md;
  EXPECT_NE(md.find("| B | **1/1** | 0.02 [0.02, 0.02] | **3.46**"), std::string::npos) << md;
  EXPECT_NE(md.find("| JITstar | **1/1** | 0.03 [0.03, 0.03] | **3.46**"), std::string::npos) << md;
  EXPECT_NE(md.find("| np4 | -200.0 % (vs A) | tie (with A) | tie (with A) |"), std::string::npos)
      << md;
  EXPECT_TRUE(tiesWith(1.0, 1.0 + 1e-12));
  EXPECT_FALSE(tiesWith(1.0, 1.0 + 1e-8));
  EXPECT_FALSE(tiesWith(1.0, std::numeric_limits<double>::infinity()));
}

TEST(BenchReport, OverrunsAreNeverNegative) {
  auto v = sample();
  // Every run ends well within its budget (elapsed - budget = -294 ms).
  for (auto& r : v) {
    r.elapsed = 0.006;
    r.cpuTime = 0.005;
  }
  const auto rows = kpiRows(v, {"np4"}, {"A", "JITstar"});
  for (const auto& row : rows) {
    EXPECT_EQ(row.worstOverrun, 0.0);
    ASSERT_TRUE(row.worstCpuOverrun);
    EXPECT_EQ(*row.worstCpuOverrun, 0.0);
  }
  const std::string md = kpiMarkdown(rows, {"np4"});
  EXPECT_NE(md.find("| np4 | A | 0.0 | 0.0 | 0 |"), std::string::npos) << md;
  EXPECT_EQ(md.substr(md.find("## Time budgets")).find("| -"), std::string::npos) << md;
  // A real overrun is shown as it is.
  v[0].elapsed = 0.35;
  EXPECT_NEAR(kpiRows(v, {"np4"}, {"A", "JITstar"})[0].worstOverrun, 0.05, 1e-12);
}

TEST(BenchReport, TheBestOtherPlannerIsNeverAVariantOfJit) {
  auto v = sample();
  // JITstar-noMP (a variant of JIT*) is better than A everywhere; JITstar-noJIT (our EIT*)
  // is a planner of its own.
  for (std::size_t i = 0; i < 4; ++i) {
    v.push_back(record("JITstar-noMP", i, true, 0.001, 0.1, 0.05));
    v.push_back(record("JITstar-paper", i, true, 0.002, 0.2, 0.06));
  }
  const std::vector<std::string> planners = {"A", "JITstar", "JITstar-noMP", "JITstar-paper"};
  const std::string md = kpiMarkdown(kpiRows(v, {"np4"}, planners), {"np4"});
  const auto other = md.find("## JIT* against the best other planner");
  const auto variants = md.find("## JIT* against its own variants");
  ASSERT_NE(other, std::string::npos) << md;
  ASSERT_NE(variants, std::string::npos) << md;
  const std::string otherSection = md.substr(other, variants - other);
  EXPECT_NE(otherSection.find("np4 | -100.0 % (vs A) | +40.0 % (vs A) | +40.0 % (vs A) |"),
            std::string::npos)
      << md;
  EXPECT_EQ(otherSection.find("(vs JITstar-"), std::string::npos) << md;
  const std::string variantSection = md.substr(variants);
  EXPECT_NE(variantSection.find("(vs JITstar-noMP)"), std::string::npos) << md;

  // Our EIT* counts as another planner.
  v.push_back(record("JITstar-noJIT", 0, true, 0.001, 0.1, 0.05));
  const std::vector<std::string> withEit = {"A", "JITstar", "JITstar-noJIT"};
  const std::string md2 = kpiMarkdown(kpiRows(v, {"np4"}, withEit), {"np4"});
  EXPECT_NE(md2.find("(vs JITstar-noJIT)"), std::string::npos) << md2;
  EXPECT_EQ(md2.find("## JIT* against its own variants"), std::string::npos) << md2;
  EXPECT_TRUE(isVariantOf("RRTConnect-raw", "RRTConnect"));
  EXPECT_FALSE(isVariantOf("JITstar-noJIT", "JITstar"));
}

TEST(BenchReport, SimplifiedPlannersAreMarkedAndExplained) {
  auto v = sample();
  for (auto& r : v) {
    if (r.planner == "A" && r.exact) {
      r.simplified = true;
      r.unsimplifiedCost = 2.0 * *r.finalCost;
    }
  }
  const auto rows = kpiRows(v, {"np4"}, {"A", "JITstar"});
  EXPECT_EQ(rows[0].simplified, 3u);
  const std::string md = kpiMarkdown(rows, {"np4"});
  EXPECT_NE(md.find("| A (simplified) | 3/4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("OMPL's path simplifier"), std::string::npos) << md;
  EXPECT_EQ(kpiMarkdown(kpiRows(sample(), {"np4"}, {"A"}), {"np4"}).find("(simplified)"),
            std::string::npos);
  // Run files keep both costs.
  const RunRecord back = runRecordFromJson(toJson(v[0]));
  EXPECT_TRUE(back.simplified);
  ASSERT_TRUE(back.unsimplifiedCost);
  EXPECT_DOUBLE_EQ(*back.unsimplifiedCost, 2.0);
  EXPECT_FALSE(toJson(v[4]).at("simplified").get<bool>());
  EXPECT_FALSE(toJson(v[4]).contains("unsimplified_cost"));
}

TEST(BenchReport, OmplLogCarriesTheCampaignsSeeds) {
  // Runs 0..3 of a campaign that starts at seed 5: seeds 5..8.
  auto records = sample();
  for (auto& r : records) r.seed = static_cast<std::uint32_t>(5 + r.run);
  const std::string log = omplLog("np4", records, {"A", "JITstar"}, "h");
  EXPECT_NE(log.find("\n5 is the random seed\n"), std::string::npos) << log;
  EXPECT_NE(log.find("uses seed 5 + r"), std::string::npos) << log;
  const OmplLogData d = parseOmplLog(log);
  EXPECT_EQ(d.seed, 5u);
  const auto& props = d.planners[0].properties;
  const auto seed = static_cast<std::size_t>(std::find(props.begin(), props.end(), "seed INTEGER") -
                                             props.begin());
  ASSERT_LT(seed, props.size());
  for (std::size_t r = 0; r < 4; ++r) {
    EXPECT_EQ(d.planners[0].runs[r][seed], std::to_string(5 + r));
  }
  // The sample's seeds 1..4: seed 1, never 0.
  EXPECT_EQ(parseOmplLog(omplLog("np4", sample(), {"A", "JITstar"}, "h")).seed, 1u);
}

}  // namespace
}  // namespace jitstar::bench
