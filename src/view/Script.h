// The path view's inline script: the slider that moves the highlighted pose.
#pragma once

namespace jitstar::view {

/** Reads the JSON in <script id="path-data"> (panels: [{id, u, v, x0, y0, minU, maxV,
 *  scale}], frames: [[[[x, y, z], ...] per arm] per frame], lengths: [arc length per
 *  frame]) and moves polylines #cur-PANEL-ARM and circles #tip-PANEL-ARM. */
extern const char* const kSliderScript;

}  // namespace jitstar::view
