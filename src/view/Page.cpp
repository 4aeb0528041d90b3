// The 3-D views' page: finding and inlining three.js, and the HTML shell.
#include "view/Page.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "jitstar/DataFiles.h"
#include "jitstar/View.h"
#include "view/Script.h"

#ifndef JITSTAR_WEB_DIR
#define JITSTAR_WEB_DIR "web"
#endif

namespace jitstar {

namespace {

constexpr const char* kModuleInWebDir = "/node_modules/three/build/three.module.min.js";

/** JITSTAR_WEB_DIR when set, else SHARE/web of an installed jitstar, else the source
 *  tree's web/. */
std::string webDirectory() {
  const char* env = std::getenv("JITSTAR_WEB_DIR");
  if (env && *env) return std::string(env);
  const std::string share = installedShareDirectory();
  if (!share.empty()) return share + "/web";
  return std::string(JITSTAR_WEB_DIR);
}

bool identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (const char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '$')) return false;
  }
  return true;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

}  // namespace

std::string threeModulePath() { return webDirectory() + kModuleInWebDir; }

void checkThreeModule() { (void)view::inlinedThree(); }

namespace view {

std::string inlineThreeModule(const std::string& text) {
  for (const char* import :
       {"import{", "import {", "import*", "import *", "import\"", "import '"}) {
    if (text.find(import) != std::string::npos) {
      throw ViewError(
          "three.js module imports other files (a three.js build newer than the one pinned in "
          "web/package.json?): the view inlines a single module");
    }
  }
  std::string lower = text;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.find("</script") != std::string::npos || lower.find("<!--") != std::string::npos) {
    throw ViewError("three.js module contains '</script' or '<!--': it cannot be inlined");
  }
  const auto at = text.rfind("export{");
  const auto close = at == std::string::npos ? at : text.find('}', at);
  if (close == std::string::npos ||
      trim(text.substr(close + 1)).find_first_not_of(';') != std::string::npos) {
    throw ViewError("three.js module does not end with an export list");
  }
  std::string object = "const THREE=Object.freeze({";
  std::stringstream items(text.substr(at + 7, close - at - 7));
  std::size_t count = 0;
  for (std::string item; std::getline(items, item, ',');) {
    item = trim(item);
    std::string local = item, exported = item;
    if (const auto as = item.find(" as "); as != std::string::npos) {
      local = trim(item.substr(0, as));
      exported = trim(item.substr(as + 4));
    }
    if (!identifier(local) || !identifier(exported)) {
      throw ViewError("three.js module: unexpected export '" + item + "'");
    }
    object += (count++ ? "," : "") + exported + ":" + local;
  }
  if (count == 0) throw ViewError("three.js module exports nothing");
  return text.substr(0, at) + "\n" + object + "});\n";
}

const std::string& inlinedThree() {
  static std::mutex mutex;
  static std::map<std::string, std::string> cache;
  const std::string path = threeModulePath();
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = cache.find(path); it != cache.end()) return it->second;
  const std::string install = "run `npm ci` in " + std::string(JITSTAR_WEB_DIR) +
                              " (scripts/deps.sh does), or set JITSTAR_WEB_DIR to a folder "
                              "holding node_modules/three";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ViewError("three.js not found at '" + path + "': " + install);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) throw ViewError("cannot read three.js at '" + path + "'");
  try {
    return cache.emplace(path, inlineThreeModule(text.str())).first->second;
  } catch (const ViewError& e) {
    throw ViewError("'" + path + "': " + e.what());
  }
}

std::string escapeHtml(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string escapeScriptJson(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

double rounded(double v) { return std::round(v * 1e5) / 1e5; }

std::string pageHtml(const std::string& title, const nlohmann::json& data,
                     const std::string& panelHtml) {
  const std::string& three = inlinedThree();
  std::string json = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  // Inside <script>, "</script" ends the element and "<!--" starts the script data's
  // escaped state, in which a later "<script" hides the element's end: no '<' may stay.
  // It can only occur inside JSON strings, where "\u003c" is the same character.
  json = escapeScriptJson(json);
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
     << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>"
     << escapeHtml(title) << "</title>\n<style>" << kViewStyle << "</style>\n</head>\n"
     << "<body data-status=\"loading\" data-errors=\"0\">\n"
     << "<div id=\"panel\">\n<h2>" << escapeHtml(title) << "</h2>\n"
     << "<div id=\"errors\" hidden></div>\n"
     << "<noscript><p class=\"error\">This view needs JavaScript.</p></noscript>\n"
     << "<p id=\"controls\"><button id=\"play\" type=\"button\">Pause</button>\n"
     << "<input type=\"range\" id=\"frame\" min=\"0\" max=\"0\" value=\"0\" step=\"1\">\n"
     << "<span id=\"frame-label\"></span></p>\n"
     << panelHtml << "<p class=\"hint\">Drag to orbit, right-drag or shift-drag to pan, "
     << "wheel to zoom, double-click to reset. URL suffix #frame=K opens paused at frame "
     << "K.</p>\n</div>\n<div id=\"view\"></div>\n"
     << "<script>" << kErrorScript << "</script>\n"
     << "<script type=\"application/json\" id=\"view-data\">" << json << "</script>\n"
     << "<script type=\"module\">\n"
     << three << "\n(" << kViewScript << ")(THREE);\n</script>\n</body>\n</html>\n";
  return os.str();
}

}  // namespace view
}  // namespace jitstar
