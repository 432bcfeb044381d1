// Private to core: the check every JSON reader makes first.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace keyanim::internal {

// Whether `j` is an object declaring "format": `format`. The type is tested
// before the value: j.value("format", "") throws on a format that is not a
// string (a damaged or hostile file's array), and the reader must answer with
// its one-line error instead.
inline bool HasJsonFormat(const nlohmann::json& j, const char* format) {
  if (!j.is_object()) return false;
  const auto it = j.find("format");
  return it != j.end() && it->is_string() && it->get_ref<const std::string&>() == format;
}

}  // namespace keyanim::internal
