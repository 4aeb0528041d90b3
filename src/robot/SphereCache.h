// The user's cache of link coverings (Spherize.h): one file per covering, named by a hash
// of everything the covering depends on, so a changed mesh, shape, option or algorithm
// finds no file and is computed again.
#pragma once

#include <string>
#include <vector>

#include "jitstar/Spherize.h"

namespace jitstar {

/** The cache folder: $JITSTAR_CACHE_DIR/spheres, else $XDG_CACHE_HOME/jitstar/spheres,
 *  else ~/.cache/jitstar/spheres; empty when none can be named (no HOME). */
std::string sphereCacheDirectory();

/** A hex digest of the link's geometry (type, sizes, origins, scale, the mesh files'
 *  bytes and the triangles read from them), the options and kSpherizeAlgorithmVersion.
 *  The link's name is not part of it (equal links share a covering). */
std::string coveringKey(const std::vector<LinkGeometry>& linkGeometry,
                        const SpherizeOptions& options);

/** A covering of the link, from the cache folder when it holds one for its key, else
 *  computed and stored there. fromCache says which; a cache that cannot be read or
 *  written adds a warning and the covering is computed (never an error). An empty
 *  folder: no cache. */
SpherizedLink cachedCovering(const std::vector<LinkGeometry>& linkGeometry,
                             const SpherizeOptions& options, const std::string& folder,
                             bool& fromCache, std::vector<std::string>& warnings);

}  // namespace jitstar
