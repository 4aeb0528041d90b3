// The 3-D views' style sheet and scripts (inlined into every page).
#pragma once

namespace jitstar::view {

/** The page's CSS: a side panel on the left, the 3-D view filling the rest. */
extern const char* const kViewStyle;

/** A classic script run before everything else: errors, unhandled rejections and
 *  console.error/warn calls are listed in #errors and counted in body[data-errors]. */
extern const char* const kErrorScript;

/** A JavaScript function expression taking the THREE namespace. It reads the JSON in
 *  <script id="view-data">, builds the scene, the orbit camera and the animation controls
 *  (#play, #frame, #frame-label), renders, and then sets body[data-status] to "ready",
 *  body[data-frame] to the frame shown and body[data-subject-box] to "x0,y0,x1,y1": the
 *  page pixels of the robot's spheres (robot views) or of the path (problem views).
 *
 *  Data of a robot view (kind "robot"): primitives [{type: box|cylinder|sphere,
 *  dimensions (MoveIt's), position [x,y,z], quaternion [x,y,z,w]}], links [{name, colour}],
 *  spheres [[link, radius]], frames [[x,y,z per sphere, flat] per frame], lengths [arc
 *  length per frame], waypoints [frame of each waypoint], traces [[x,y,z per frame, flat]
 *  per arm], arms [tip link], extent {min, max}.
 *
 *  Data of a problem view (kind "problem"): dimension (2 or 3), bounds [[lo, hi]], boxes
 *  [{center, widths}], start, goal, path [[x,y(,z)]], frames [point per frame, on the
 *  path], lengths, forward/reverse/other [[x1,y1(,z1),x2,y2(,z2)] per edge, flat]. */
extern const char* const kViewScript;

}  // namespace jitstar::view
