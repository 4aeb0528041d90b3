// Benchmark statistics per problem and planner: the KPI table (PDT/paper Table I) and
// cost/success curves over time (paper Fig. 3).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "jitstar/Bench.h"
#include "jitstar/Statistics.h"

namespace jitstar::bench {

/** min / median / max of values that may be infinite (a run without a solution). */
struct Spread {
  double median{0.0}, min{0.0}, max{0.0};
};
Spread spreadOf(std::vector<double> values);

struct KpiRow {
  std::string problem, planner;
  std::size_t runs{0}, successes{0};
  double timeLimit{0.0};
  Spread tInit, cInit, cFinal;
  /** Largest overrun, elapsed - budget, over the runs (s), setup included; 0 when every
   *  run ended within its budget. */
  double worstOverrun{0.0};
  /** Largest CPU time - budget over the runs that recorded CPU time (s), at least 0: the
   *  planner's own overrun, without the time the machine did not run it. */
  std::optional<double> worstCpuOverrun;
  std::size_t failures{0};    ///< runs that crashed, were killed or returned an invalid path
  std::size_t simplified{0};  ///< runs whose path was simplified (RunRecord::simplified)
  double successRate() const { return runs ? double(successes) / double(runs) : 0.0; }
};

/** Rows in the order of problems and planners given. */
std::vector<KpiRow> kpiRows(const std::vector<RunRecord>& records,
                            const std::vector<std::string>& problems,
                            const std::vector<std::string>& planners);

std::string kpiCsv(const std::vector<KpiRow>& rows);
std::string kpiMarkdown(const std::vector<KpiRow>& rows, const std::vector<std::string>& problems);

/** Robot path metrics (min sigma_min per arm, largest self-collision risk) as medians
 *  over the solved runs of each problem and planner; empty when no run has metrics. */
/** The mesh check of the exact robot paths (a config's mesh_check): per problem and
 *  planner, the paths valid against the original collision geometry, of those checked;
 *  empty when no run was checked. */
std::string meshCheckMarkdown(const std::vector<RunRecord>& records,
                              const std::vector<std::string>& problems,
                              const std::vector<std::string>& planners);

std::string metricsMarkdown(const std::vector<RunRecord>& records,
                            const std::vector<std::string>& problems,
                            const std::vector<std::string>& planners);

/** Cost and success over time of one problem, every planner, on a log-spaced grid. */
nlohmann::ordered_json curvesJson(const std::vector<RunRecord>& records, const std::string& problem,
                                  const std::vector<std::string>& planners, double logPeriod);

/** Whether two medians tie: equal within a relative kTieTolerance (1e-9), or both the
 *  same infinity. Ties are all bold, and a gain between them is none. */
bool tiesWith(double a, double b);

/** elapsed - budget, at least 0. */
double overrun(double elapsed, double budget);

/** Whether planner is another variant of base's base planner (PlannerTraits::base). */
bool isVariantOf(const std::string& planner, const std::string& base);

}  // namespace jitstar::bench
