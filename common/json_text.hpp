#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace ob {

//! nlohmann's dump() that cannot throw on text: a string that is not UTF-8 is written with U+FFFD
//! in place of its bad bytes instead of throwing type_error 316 after a run's work is done. Input
//! text is checked at load time (common/yaml_document, requireText); this is the last line.
//! Valid text gives exactly the bytes of `j.dump(indent)`. For nlohmann::json and ordered_json.
template <class Json>
std::string dumpJson(const Json& j, int indent = -1) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace ob
