// jitstar spherize ROBOT.urdf --out OUT.urdf: the URDF with each link's mesh, box and
// cylinder collision geometry replaced by spheres covering it, and a per-link report.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "Commands.h"
#include "jitstar/Files.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotGeometry.h"
#include "jitstar/Spherize.h"

namespace jitstar::cli {

namespace {

struct SpherizeCommandOptions {
  std::string urdf;
  std::string out;
  std::string report;
  std::size_t maxSpheres{kDefaultMaxSpheresPerLink};
  std::vector<std::string> packagePath;
};

const char* typeName(LinkGeometry::Type t) {
  switch (t) {
    case LinkGeometry::Type::Mesh:
      return "mesh";
    case LinkGeometry::Type::Box:
      return "box";
    case LinkGeometry::Type::Cylinder:
      return "cylinder";
    case LinkGeometry::Type::Sphere:
      return "sphere";
  }
  return "";
}

std::string fixed(double v, int digits) {
  char out[64];
  std::snprintf(out, sizeof out, "%.*f", digits, v);
  return out;
}

}  // namespace

Command addSpherizeCommand(CLI::App& parent) {
  auto opts = std::make_shared<SpherizeCommandOptions>();
  CLI::App* app = parent.add_subcommand(
      "spherize",
      "Write a URDF whose links' mesh, box and cylinder collision geometry is replaced by "
      "spheres covering it (links with <sphere>s keep them), and report each link's "
      "covering");
  app->add_option("urdf", opts->urdf, "The robot's URDF")->required();
  app->add_option("--out", opts->out, "The spherized URDF to write")->required();
  app->add_option("--max-spheres-per-link", opts->maxSpheres,
                  "The most spheres a link gets (default " +
                      std::to_string(kDefaultMaxSpheresPerLink) +
                      "; each link gets the fewest that keep its covering within 2.5 cm)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000}));
  app->add_option("--package-path", opts->packagePath,
                  "A folder of packages for package://PKG/... mesh names (DIR/PKG/...); "
                  "repeatable, searched before JITSTAR_PACKAGE_PATH and the URDF's folders")
      ->allow_extra_args(false);
  app->add_option("--report", opts->report, "Also write the report as JSON to this file");

  Command cmd;
  cmd.app = app;
  cmd.run = [opts, app]() {
    requireNonEmpty(*app, "--out", opts->out);
    requireNonEmpty(*app, "--report", opts->report);
    checkOutputFile(opts->out, "--out");
    if (!opts->report.empty()) checkOutputFile(opts->report, "--report");
    if (sameFile(opts->out, opts->urdf)) {
      throw UsageError("--out: '" + opts->out + "' is the input URDF");
    }
    for (const std::string& dir : opts->packagePath) {
      if (dir.empty()) throw UsageError("--package-path: the folder name is empty");
    }
    const auto start = std::chrono::steady_clock::now();
    GeometryOptions geometryOptions;
    geometryOptions.packagePath = opts->packagePath;
    geometryOptions.spheresOnlyWhereGiven = true;
    std::vector<LinkGeometry> geometry;
    std::string text;
    try {
      geometry = loadCollisionGeometry(opts->urdf, geometryOptions);
      text = readInputFile(opts->urdf, kMaxInputFileBytes, "URDF");
    } catch (const RobotError& e) {
      throw UsageError(e.what());
    }
    // The links to cover: those with no <sphere> (the others keep their spheres).
    std::map<std::string, std::vector<LinkGeometry>> byLink;
    std::vector<std::string> order;
    for (const LinkGeometry& g : geometry) {
      if (!byLink.count(g.link)) order.push_back(g.link);
      byLink[g.link].push_back(g);
    }
    SpherizeOptions options;
    options.maxSpheresPerLink = opts->maxSpheres;
    options.measureVolume = true;
    std::vector<SpherizedLink> covered;
    nlohmann::ordered_json links = nlohmann::ordered_json::array();
    std::size_t total = 0;
    std::cout << "link                            geometry       spheres  over-approx [mm]  "
                 "volume ratio\n";
    for (const std::string& link : order) {
      const auto& g = byLink[link];
      std::string kinds;
      for (const LinkGeometry& e : g) {
        const std::string k = typeName(e.type);
        if (kinds.find(k) == std::string::npos) kinds += (kinds.empty() ? "" : "+") + k;
      }
      const bool onlySpheres = std::all_of(g.begin(), g.end(), [](const LinkGeometry& e) {
        return e.type == LinkGeometry::Type::Sphere;
      });
      nlohmann::ordered_json entry{{"link", link}, {"geometry", kinds}};
      if (onlySpheres) {
        total += g.size();
        entry["spheres"] = g.size();
        entry["spherized"] = false;
        std::printf("%-31s %-14s %7zu  (its own spheres)\n", link.c_str(), kinds.c_str(), g.size());
      } else {
        covered.push_back(spherizeLink(g, options));
        const SpherizedLink& s = covered.back();
        total += s.spheres.size();
        entry["spheres"] = s.spheres.size();
        entry["spherized"] = true;
        entry["over_approximation_m"] = s.overApproximation;
        entry["volume_ratio"] = s.volumeRatio;
        entry["volume_basis"] = s.volumeBasis;
        std::printf("%-31s %-14s %7zu  %16s  %s (%s)\n", link.c_str(), kinds.c_str(),
                    s.spheres.size(), fixed(1000 * s.overApproximation, 1).c_str(),
                    fixed(s.volumeRatio, 2).c_str(),
                    s.volumeBasis == "mesh" ? "of the solid" : "of the convex hull");
      }
      links.push_back(entry);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << total << " spheres on " << order.size() << " links (" << covered.size()
              << " spherized) in " << fixed(seconds, 2) << " s; written to " << opts->out << '\n';
    writeFileAtomically(opts->out, spherizedUrdf(text, covered), "--out");
    if (!opts->report.empty()) {
      nlohmann::ordered_json report{{"urdf", opts->urdf},
                                    {"out", opts->out},
                                    {"max_spheres_per_link", opts->maxSpheres},
                                    {"algorithm", kSpherizeAlgorithmVersion},
                                    {"spheres", total},
                                    {"seconds", seconds},
                                    {"links", links}};
      writeFileAtomically(opts->report, report.dump(2) + "\n", "--report");
    }
    return 0;
  };
  return cmd;
}

}  // namespace jitstar::cli
