// JSON input (problem files, benchmark configs): parsed as nlohmann::json parses it, but
// an object that names a key twice is refused (the parser would keep the last value and
// silently drop the others).
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace jitstar {

/** JSON text that parses but is not acceptable input; what() says why. */
class JsonInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** Parses text. Throws JsonInputError "duplicate key 'K'" (with " in 'A.B'", the keys of
 *  the enclosing objects, when nested) for a key given twice in one object, and
 *  nlohmann::json::exception for text that is not JSON. */
nlohmann::json parseJsonInput(const std::string& text);

}  // namespace jitstar
