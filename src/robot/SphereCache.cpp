#include "robot/SphereCache.h"

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace jitstar {

namespace {

/** Two 64-bit FNV-1a hashes with different bases and a final mix: a 128-bit digest. */
class Digest {
 public:
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      a_ = (a_ ^ bytes[i]) * 0x100000001b3ull;
      b_ = (b_ ^ bytes[i]) * 0x100000001b3ull;
      b_ ^= b_ >> 29;
    }
  }
  void add(double v) { add(&v, sizeof v); }
  void add(std::uint64_t v) { add(&v, sizeof v); }
  void add(const std::string& s) {
    add(static_cast<std::uint64_t>(s.size()));
    add(s.data(), s.size());
  }
  std::string hex() const {
    char out[33];
    std::snprintf(out, sizeof out, "%016llx%016llx", static_cast<unsigned long long>(mix(a_)),
                  static_cast<unsigned long long>(mix(b_)));
    return out;
  }

 private:
  static std::uint64_t mix(std::uint64_t x) {
    x ^= x >> 33;
    x *= 0xff51afd7ed558ccdull;
    x ^= x >> 33;
    x *= 0xc4ceb9fe1a85ec53ull;
    return x ^ (x >> 33);
  }
  std::uint64_t a_{0xcbf29ce484222325ull};
  std::uint64_t b_{0x84222325cbf29ce4ull};
};

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json toJson(const SpherizedLink& s, const std::string& key) {
  nlohmann::json spheres = nlohmann::json::array();
  for (const LinkSphere& b : s.spheres) {
    spheres.push_back({b.center.x(), b.center.y(), b.center.z(), b.radius});
  }
  return {{"algorithm", kSpherizeAlgorithmVersion},
          {"key", key},
          {"kept_spheres", s.keptSpheres},
          {"over_approximation", s.overApproximation},
          {"pieces", s.triangles},
          {"spheres", spheres}};
}

/** The covering in a cache file, or false when the file is not one for this key. */
bool fromJson(const nlohmann::json& j, const std::string& key, SpherizedLink& out) {
  if (!j.is_object() || j.value("key", "") != key ||
      j.value("algorithm", -1) != kSpherizeAlgorithmVersion) {
    return false;
  }
  const auto& spheres = j.at("spheres");
  if (!spheres.is_array() || spheres.empty()) return false;
  out.spheres.clear();
  for (const auto& b : spheres) {
    if (!b.is_array() || b.size() != 4) return false;
    LinkSphere s;
    s.center = Eigen::Vector3d(b[0].get<double>(), b[1].get<double>(), b[2].get<double>());
    s.radius = b[3].get<double>();
    if (!s.center.allFinite() || !std::isfinite(s.radius) || s.radius < 0) return false;
    out.spheres.push_back(s);
  }
  out.keptSpheres = j.at("kept_spheres").get<std::size_t>();
  out.overApproximation = j.at("over_approximation").get<double>();
  out.triangles = j.at("pieces").get<std::size_t>();
  return out.keptSpheres <= out.spheres.size();
}

}  // namespace

std::string sphereCacheDirectory() {
  const auto env = [](const char* name) {
    const char* v = std::getenv(name);
    return std::string(v ? v : "");
  };
  if (!env("JITSTAR_CACHE_DIR").empty()) return env("JITSTAR_CACHE_DIR") + "/spheres";
  if (!env("XDG_CACHE_HOME").empty()) return env("XDG_CACHE_HOME") + "/jitstar/spheres";
  if (!env("HOME").empty()) return env("HOME") + "/.cache/jitstar/spheres";
  return "";
}

std::string coveringKey(const std::vector<LinkGeometry>& linkGeometry,
                        const SpherizeOptions& options) {
  Digest d;
  d.add(static_cast<std::uint64_t>(kSpherizeAlgorithmVersion));
  d.add(static_cast<std::uint64_t>(options.maxSpheresPerLink));
  d.add(options.tolerance);
  d.add(options.relativeTolerance);
  d.add(options.seed);
  for (const LinkGeometry& g : linkGeometry) {
    d.add(static_cast<std::uint64_t>(g.type));
    for (int i = 0; i < 3; ++i) d.add(g.dims[i]);
    for (int i = 0; i < 16; ++i) d.add(g.origin.matrix().data()[i]);
    for (int i = 0; i < 3; ++i) d.add(g.scale[i]);
    if (g.type != LinkGeometry::Type::Mesh) continue;
    d.add(fileBytes(g.meshFile));
    d.add(static_cast<std::uint64_t>(g.vertices.size()));
    for (const auto& v : g.vertices) d.add(v.data(), 3 * sizeof(double));
    d.add(static_cast<std::uint64_t>(g.triangles.size()));
    for (const auto& t : g.triangles) d.add(t.data(), 3 * sizeof(int));
  }
  return d.hex();
}

SpherizedLink cachedCovering(const std::vector<LinkGeometry>& linkGeometry,
                             const SpherizeOptions& options, const std::string& folder,
                             bool& fromCache, std::vector<std::string>& warnings) {
  fromCache = false;
  SpherizeOptions measured = options;
  measured.measureVolume = false;
  if (folder.empty()) return spherizeLink(linkGeometry, measured);
  const std::string key = coveringKey(linkGeometry, measured);
  const std::string file = folder + "/" + key + ".json";
  std::error_code ec;
  if (std::filesystem::is_regular_file(file, ec)) {
    SpherizedLink cached;
    cached.link = linkGeometry.empty() ? "" : linkGeometry.front().link;
    bool good = false;
    try {
      std::ifstream in(file);
      good = fromJson(nlohmann::json::parse(in), key, cached);
    } catch (const std::exception&) {
      good = false;
    }
    if (good) {
      fromCache = true;
      return cached;
    }
    warnings.push_back("sphere cache file '" + file + "' is not a covering of link '" +
                       cached.link + "': computed again");
  }
  SpherizedLink s = spherizeLink(linkGeometry, measured);
  std::filesystem::create_directories(folder, ec);
  const std::string temporary = file + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << toJson(s, key).dump() << '\n';
    out.close();
    if (!out) ec = std::make_error_code(std::errc::io_error);
  }
  if (!ec) std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    warnings.push_back("sphere cache folder '" + folder +
                       "' cannot be written: the covering of link '" + s.link +
                       "' is computed again next time (JITSTAR_CACHE_DIR sets the folder)");
  }
  return s;
}

}  // namespace jitstar
