// The HTML shell the 3-D views share: three.js inlined as a module script, the view's data
// as JSON, the controls and the view script.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace jitstar::view {

/** three.js's module text with its final `export{a as B,...}` turned into
 *  `const THREE={B:a,...};`, so that the view script can follow it in the same inline
 *  module. Throws ViewError when the text has imports or no final export list. */
std::string inlineThreeModule(const std::string& moduleText);

/** The inlinable three.js (read once from threeModulePath(), then cached). */
const std::string& inlinedThree();

/** A whole page: title, the JSON data (kind "robot" or "problem", see Script.h), an HTML
 *  fragment for the side panel below the controls (already escaped), three.js and the view
 *  script. */
std::string pageHtml(const std::string& title, const nlohmann::json& data,
                     const std::string& panelHtml);

/** Text for HTML element content and attribute values. */
std::string escapeHtml(const std::string& text);

/** JSON text for a script element's content: every '<' (only ever inside a string)
 *  written as the escape \u003c, so that no "</script" or "<!--" of the data can end or
 *  upset the element. */
std::string escapeScriptJson(const std::string& json);

/** A coordinate rounded to 1e-5 for the page's JSON (shorter text, same picture). */
double rounded(double v);

}  // namespace jitstar::view
