#include "bench/report/Report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "jitstar/Planners.h"

namespace jitstar::bench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kConfidence = 0.99;
/** Values this close (relative) are equal in the tables: no bold winner, no gain. */
constexpr double kTieTolerance = 1e-9;

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

std::string cell(double v, bool best) {
  const std::string s = std::isinf(v) ? "∞" : num(v);
  return best ? "**" + s + "**" : s;
}

std::vector<const RunRecord*> select(const std::vector<RunRecord>& records,
                                     const std::string& problem, const std::string& planner) {
  std::vector<const RunRecord*> out;
  for (const auto& r : records) {
    if (r.problem == problem && r.planner == planner) out.push_back(&r);
  }
  return out;
}

nlohmann::ordered_json finiteOrNull(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

Spread spreadOf(std::vector<double> values) {
  Spread s;
  if (values.empty()) return {kInf, kInf, kInf};
  std::sort(values.begin(), values.end());
  s.median = values[stats::percentileIndex(0.5, values.size())];
  s.min = values.front();
  s.max = values.back();
  return s;
}

bool tiesWith(double a, double b) {
  if (a == b) return true;
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  return std::abs(a - b) <= kTieTolerance * std::max(std::abs(a), std::abs(b));
}

double overrun(double elapsed, double budget) { return std::max(0.0, elapsed - budget); }

bool isVariantOf(const std::string& planner, const std::string& base) {
  return planner != base && plannerTraits(planner).base == plannerTraits(base).base;
}

std::vector<KpiRow> kpiRows(const std::vector<RunRecord>& records,
                            const std::vector<std::string>& problems,
                            const std::vector<std::string>& planners) {
  std::vector<KpiRow> rows;
  for (const auto& problem : problems) {
    for (const auto& planner : planners) {
      const auto runs = select(records, problem, planner);
      if (runs.empty()) continue;
      KpiRow row;
      row.problem = problem;
      row.planner = planner;
      row.runs = runs.size();
      row.timeLimit = runs.front()->timeLimit;
      std::vector<double> t, ci, cf;
      row.worstOverrun = 0.0;
      for (const RunRecord* r : runs) {
        row.worstOverrun = std::max(row.worstOverrun, overrun(r->elapsed, r->timeLimit));
        if (r->cpuTime) {
          const double cpu = overrun(*r->cpuTime, r->timeLimit);
          row.worstCpuOverrun = std::max(row.worstCpuOverrun.value_or(cpu), cpu);
        }
        const bool broken = r->status.rfind("crashed", 0) == 0 ||
                            r->status.rfind("killed", 0) == 0 ||
                            r->status.rfind("failed", 0) == 0 || pathRejected(*r);
        row.failures += broken ? 1 : 0;
        row.simplified += r->simplified ? 1 : 0;
        const bool ok = r->exact && r->initialTime && r->finalCost;
        row.successes += ok ? 1 : 0;
        t.push_back(ok ? *r->initialTime : kInf);
        ci.push_back(ok && r->initialCost ? *r->initialCost : kInf);
        cf.push_back(ok ? *r->finalCost : kInf);
      }
      row.tInit = spreadOf(t);
      row.cInit = spreadOf(ci);
      row.cFinal = spreadOf(cf);
      rows.push_back(row);
    }
  }
  return rows;
}

std::string kpiCsv(const std::vector<KpiRow>& rows) {
  std::ostringstream os;
  os << "problem,planner,runs,success_rate,t_init_median,t_init_min,t_init_max,c_init_median,"
        "c_init_min,c_init_max,c_final_median,c_final_min,c_final_max\n";
  for (const auto& r : rows) {
    os << r.problem << ',' << r.planner << ',' << r.runs << ',' << num(r.successRate());
    for (const Spread* s : {&r.tInit, &r.cInit, &r.cFinal}) {
      os << ',' << num(s->median) << ',' << num(s->min) << ',' << num(s->max);
    }
    os << '\n';
  }
  return os.str();
}

namespace {

/** JIT*'s improvement over the best median of the rows `eligible` admits, per column. */
struct Summary {
  std::string problem, versus[3];
  double gain[3]{};
  bool valid[3]{};
  bool tie[3]{};
};

template <typename Eligible>
std::optional<Summary> summaryOf(const std::string& problem, const std::vector<const KpiRow*>& mine,
                                 const KpiRow& jit, Eligible eligible) {
  Summary s;
  s.problem = problem;
  bool any = false;
  for (int k = 0; k < 3; ++k) {
    const auto median = [k](const KpiRow& r) {
      return k == 0 ? r.tInit.median : k == 1 ? r.cInit.median : r.cFinal.median;
    };
    double other = kInf;
    for (const KpiRow* r : mine) {
      if (!eligible(r->planner)) continue;
      any = true;
      const double v = median(*r);
      if (v < other || s.versus[k].empty()) {
        other = v;
        s.versus[k] = r->planner;
      }
    }
    const double mineMedian = median(jit);
    if (std::isfinite(other) && other > 0.0 && std::isfinite(mineMedian)) {
      s.tie[k] = tiesWith(other, mineMedian);
      s.gain[k] = s.tie[k] ? 0.0 : 100.0 * (other - mineMedian) / other;
      s.valid[k] = true;
    }
  }
  if (!any) return std::nullopt;
  return s;
}

void summaryTable(std::ostringstream& os, const std::vector<Summary>& summaries) {
  os << "| problem | t_init | c_init | c_final |\n|---|---|---|---|\n";
  for (const auto& s : summaries) {
    os << "| " << s.problem << " |";
    for (int k = 0; k < 3; ++k) {
      if (s.valid[k]) {
        char buf[160];
        if (s.tie[k]) {
          std::snprintf(buf, sizeof(buf), " tie (with %s) |", s.versus[k].c_str());
        } else {
          std::snprintf(buf, sizeof(buf), " %+.1f %% (vs %s) |", s.gain[k], s.versus[k].c_str());
        }
        os << buf;
      } else {
        os << " n/a |";
      }
    }
    os << '\n';
  }
}

}  // namespace

std::string kpiMarkdown(const std::vector<KpiRow>& rows, const std::vector<std::string>& problems) {
  std::ostringstream os;
  os << "# Benchmark results\n\n"
     << "Medians over all runs with [min, max]; a run without a solution counts as ∞. "
     << "Best value per column in bold (values within a relative 1e-9 of it tie and are "
        "bold too). t_init in seconds, costs are path lengths.";
  if (std::any_of(rows.begin(), rows.end(), [](const KpiRow& r) { return r.simplified > 0; })) {
    os << " A planner marked (simplified) stops at its first path; that path, once "
          "re-validated, is shortened by OMPL's path simplifier within the rest of the "
          "budget and re-validated again: c_init is the path as found, c_final the "
          "simplified one (run files: simplified, unsimplified_cost).";
  }
  os << "\n";
  std::vector<Summary> summaries, variantSummaries;
  for (const auto& problem : problems) {
    std::vector<const KpiRow*> mine;
    for (const auto& r : rows) {
      if (r.problem == problem) mine.push_back(&r);
    }
    if (mine.empty()) continue;
    os << "\n## " << problem << " (budget " << num(mine.front()->timeLimit) << " s, "
       << mine.front()->runs << " runs)\n\n"
       << "| planner | success | t_init median [min, max] | c_init median [min, max] | "
          "c_final median [min, max] |\n|---|---|---|---|---|\n";
    double bestSuccess = 0.0;
    double best[3] = {kInf, kInf, kInf};
    for (const KpiRow* r : mine) {
      bestSuccess = std::max(bestSuccess, r->successRate());
      best[0] = std::min(best[0], r->tInit.median);
      best[1] = std::min(best[1], r->cInit.median);
      best[2] = std::min(best[2], r->cFinal.median);
    }
    for (const KpiRow* r : mine) {
      os << "| " << r->planner << (r->simplified > 0 ? " (simplified)" : "") << " | "
         << (r->successRate() == bestSuccess ? "**" : "") << r->successes << "/" << r->runs
         << (r->successRate() == bestSuccess ? "**" : "") << " |";
      const Spread* spreads[3] = {&r->tInit, &r->cInit, &r->cFinal};
      for (int k = 0; k < 3; ++k) {
        const Spread& s = *spreads[k];
        const bool isBest = std::isfinite(s.median) && tiesWith(s.median, best[k]);
        os << ' ' << cell(s.median, isBest) << " [" << cell(s.min, false) << ", "
           << cell(s.max, false) << "] |";
      }
      os << '\n';
    }
    const auto jit = std::find_if(mine.begin(), mine.end(),
                                  [](const KpiRow* r) { return r->planner == kDefaultPlanner; });
    if (jit == mine.end()) continue;
    // Other planners: another base planner than JIT*'s (PlannerTraits::base); JIT*'s own
    // variants apart.
    const std::string base = plannerTraits(kDefaultPlanner).base;
    if (auto s = summaryOf(problem, mine, **jit,
                           [&base](const std::string& p) { return plannerTraits(p).base != base; }))
      summaries.push_back(*s);
    if (auto s = summaryOf(problem, mine, **jit,
                           [](const std::string& p) { return isVariantOf(p, kDefaultPlanner); }))
      variantSummaries.push_back(*s);
  }
  if (!summaries.empty()) {
    os << "\n## JIT* against the best other planner\n\n"
       << "Improvement of JITstar's median over the best median of the other planners, in "
          "percent; negative: JIT* is worse; a tie: within a relative 1e-9. Other planners "
          "are planners of another base planner: JIT*'s own variants (ablations and options, "
          "e.g. JITstar-paper, JITstar-noMP) are compared in the next section; JITstar-noJIT, "
          "our EIT*, is a planner of its own. The planner compared with is named.\n\n";
    summaryTable(os, summaries);
  }
  if (!variantSummaries.empty()) {
    os << "\n## JIT* against its own variants\n\n"
       << "Improvement of JITstar's median over the best median of its variants in the "
          "campaign (ablations and options of JIT*), in percent, as above.\n\n";
    summaryTable(os, variantSummaries);
  }
  os << "\n## Time budgets\n\n"
     << "Worst overrun (elapsed wall time beyond the budget, setup included; 0 when every "
        "run ended within it) per planner and problem, in milliseconds; runs that crashed, "
        "were killed or returned a path that failed re-validation are counted. The CPU "
        "column is the planning thread's CPU time beyond the budget: the planner's own "
        "overrun, without time the machine spent elsewhere (other processes, a CPU "
        "quota).\n\n| problem | planner | worst overrun [ms] "
        "| worst CPU overrun [ms] | crashed / killed / invalid |\n|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    char wall[64];
    char cpu[64] = "n/a";
    std::snprintf(wall, sizeof(wall), "%.1f", 1000.0 * r.worstOverrun);
    if (r.worstCpuOverrun) std::snprintf(cpu, sizeof(cpu), "%.1f", 1000.0 * *r.worstCpuOverrun);
    os << "| " << r.problem << " | " << r.planner << " | " << wall << " | " << cpu << " | "
       << r.failures << " |\n";
  }
  return os.str();
}

std::string meshCheckMarkdown(const std::vector<RunRecord>& records,
                              const std::vector<std::string>& problems,
                              const std::vector<std::string>& planners) {
  const bool any = std::any_of(records.begin(), records.end(),
                               [](const RunRecord& r) { return r.metrics.contains("mesh_valid"); });
  if (!any) return "";
  std::ostringstream os;
  os << "\n## Paths against the original collision geometry\n\n"
     << "The solved runs' paths checked every 0.002 rad against the robot's meshes (its "
        "original URDF, FCL) and the scene (MeshCheck.h): how many are free of scene and "
        "self contacts, and how many states collide with the scene and between links.\n\n"
     << "| problem | planner | mesh-valid paths | fraction | paths with scene contacts | "
        "paths with self contacts |\n"
     << "|---|---|---|---|---|---|\n";
  for (const auto& problem : problems) {
    for (const auto& planner : planners) {
      std::size_t checked = 0, valid = 0, scene = 0, self = 0;
      for (const RunRecord* r : select(records, problem, planner)) {
        if (!r->exact || !r->metrics.contains("mesh_valid")) continue;
        ++checked;
        valid += r->metrics.at("mesh_valid").get<bool>();
        scene += r->metrics.at("mesh_colliding_states").get<std::size_t>() > 0;
        self += r->metrics.at("mesh_self_colliding_states").get<std::size_t>() > 0;
      }
      if (checked == 0) continue;
      os << "| " << problem << " | " << planner << " | " << valid << "/" << checked << " | "
         << num(static_cast<double>(valid) / static_cast<double>(checked)) << " | " << scene
         << " | " << self << " |\n";
    }
  }
  return os.str();
}

std::string metricsMarkdown(const std::vector<RunRecord>& records,
                            const std::vector<std::string>& problems,
                            const std::vector<std::string>& planners) {
  const bool any = std::any_of(records.begin(), records.end(),
                               [](const RunRecord& r) { return !r.metrics.empty(); });
  if (!any) return "";
  std::ostringstream os;
  os << "\n## Motion performance of the solutions\n\n"
     << "Medians over the solved runs (with [min, max]): the smallest sigma_min of each "
        "arm's Jacobian along the path (interpolated at 0.03 rad; higher is farther from "
        "singularities) and the largest self-collision danger-field risk along it (lower "
        "is better; samples are rejected at 0.018); and how many of the solved runs' paths "
        "hold a colliding state when checked independently every 0.001 rad (the model's "
        "spheres placed by its own kinematics against the scene and each other, "
        "ReferenceCheck.h), with the deepest penetration among them.\n\n"
     << "| problem | planner | solved | min sigma_min per arm | max self-collision risk | "
        "paths colliding at 0.001 rad | deepest [mm] |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const auto& problem : problems) {
    for (const auto& planner : planners) {
      std::vector<std::vector<double>> sigma;
      std::vector<double> risk;
      std::size_t runs = 0, fineChecked = 0, fineColliding = 0;
      double deepest = 0.0;
      for (const RunRecord* r : select(records, problem, planner)) {
        ++runs;
        if (!r->exact || r->metrics.empty()) continue;
        if (r->metrics.contains("fine_colliding_states")) {
          ++fineChecked;
          if (r->metrics.at("fine_colliding_states").get<std::size_t>() > 0) {
            ++fineColliding;
            deepest = std::max(deepest, -r->metrics.at("fine_min_clearance").get<double>());
          }
        }
        const auto& s = r->metrics.at("min_sigma_min");
        if (sigma.size() < s.size()) sigma.resize(s.size());
        for (std::size_t a = 0; a < s.size(); ++a) sigma[a].push_back(s.at(a).get<double>());
        risk.push_back(r->metrics.at("max_self_collision_risk").get<double>());
      }
      if (runs == 0) continue;
      os << "| " << problem << " | " << planner << " | " << risk.size() << "/" << runs << " |";
      if (risk.empty()) {
        os << " n/a | n/a | n/a | n/a |\n";
        continue;
      }
      for (std::size_t a = 0; a < sigma.size(); ++a) {
        const Spread sp = spreadOf(sigma[a]);
        os << (a ? "; " : " ") << num(sp.median) << " [" << num(sp.min) << ", " << num(sp.max)
           << "]";
      }
      const Spread rs = spreadOf(risk);
      os << " | " << num(rs.median) << " [" << num(rs.min) << ", " << num(rs.max) << "] | ";
      if (fineChecked == 0) {
        os << "n/a | n/a |\n";
      } else {
        os << fineColliding << "/" << fineChecked << " | "
           << (fineColliding > 0 ? num(1000.0 * deepest) : std::string("-")) << " |\n";
      }
    }
  }
  return os.str();
}

nlohmann::ordered_json curvesJson(const std::vector<RunRecord>& records, const std::string& problem,
                                  const std::vector<std::string>& planners, double logPeriod) {
  double budget = 0.0;
  double first = kInf;
  for (const auto& r : records) {
    if (r.problem != problem) continue;
    budget = std::max(budget, std::min(r.timeLimit, std::max(r.elapsed, 1e-3)));
    if (r.exact && r.initialTime) first = std::min(first, *r.initialTime);
  }
  if (budget <= 0.0) budget = 1.0;
  const double tMin =
      std::clamp(std::isfinite(first) ? 0.5 * first : budget / 1000.0, budget * 1e-5, budget / 2.0);
  constexpr int kPoints = 120;
  std::vector<double> times(kPoints);
  for (int i = 0; i < kPoints; ++i) {
    times[i] = tMin * std::pow(budget / tMin, double(i) / (kPoints - 1));
  }
  nlohmann::ordered_json j;
  j["problem"] = problem;
  j["budget"] = budget;
  j["confidence"] = kConfidence;
  j["times"] = times;
  nlohmann::ordered_json series = nlohmann::ordered_json::object();
  for (const auto& planner : planners) {
    const auto runs = select(records, problem, planner);
    if (runs.empty()) continue;
    std::vector<stats::CostCurve> curves;
    std::vector<double> solvedAt;
    for (const RunRecord* r : runs) {
      curves.emplace_back(r->exact ? r->costHistory : std::vector<std::pair<double, double>>{},
                          logPeriod);
      solvedAt.push_back(r->exact && r->initialTime ? *r->initialTime : kInf);
    }
    nlohmann::ordered_json s;
    s["runs"] = runs.size();
    // (Filled locally: references into an ordered_json die when it grows.)
    auto median = nlohmann::ordered_json::array();
    auto lower = nlohmann::ordered_json::array();
    auto upper = nlohmann::ordered_json::array();
    auto success = nlohmann::ordered_json::array();
    auto successLower = nlohmann::ordered_json::array();
    auto successUpper = nlohmann::ordered_json::array();
    for (const double t : times) {
      std::vector<double> costs;
      costs.reserve(curves.size());
      for (const auto& c : curves) costs.push_back(c.at(t));
      const auto m = stats::medianWithInterval(costs, kConfidence);
      median.push_back(finiteOrNull(m.median));
      lower.push_back(m.lower ? finiteOrNull(*m.lower) : nlohmann::ordered_json(nullptr));
      upper.push_back(m.upper ? finiteOrNull(*m.upper) : nlohmann::ordered_json(nullptr));
      const auto k = static_cast<std::size_t>(
          std::count_if(solvedAt.begin(), solvedAt.end(), [t](double s) { return s <= t; }));
      const auto [lo, hi] = stats::clopperPearson(k, runs.size(), kConfidence);
      success.push_back(double(k) / double(runs.size()));
      successLower.push_back(lo);
      successUpper.push_back(hi);
    }
    s["median"] = std::move(median);
    s["median_lower"] = std::move(lower);
    s["median_upper"] = std::move(upper);
    s["success"] = std::move(success);
    s["success_lower"] = std::move(successLower);
    s["success_upper"] = std::move(successUpper);
    series[planner] = std::move(s);
  }
  j["planners"] = series;
  return j;
}

}  // namespace jitstar::bench
