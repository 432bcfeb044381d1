// Private to core: integers read from untrusted JSON.
#pragma once

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace keyanim::internal {

// Thrown by JsonInt on a value that is not an integer in range; readers catch
// it with the json exceptions (as std::exception) and answer with their
// one-line error.
class JsonIntError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `v` as an integer of type T within [lo, hi]. nlohmann's get<int>() converts
// a float with static_cast, which is undefined behaviour outside int's range
// (a fuzzer's 2.9e113) and silently truncates 2.5; an integer outside T wraps.
// Readers of files a user brings call this instead. `what` names the field.
template <class T = int>
T JsonInt(const nlohmann::json& v, const char* what,
          std::int64_t lo = std::numeric_limits<T>::min(),
          std::int64_t hi = static_cast<std::int64_t>(
              std::numeric_limits<T>::max() > static_cast<std::uint64_t>(INT64_MAX)
                  ? INT64_MAX
                  : std::numeric_limits<T>::max())) {
  if (!v.is_number_integer())
    throw JsonIntError(std::string("field '") + what + "' is " +
                       (v.is_number() ? v.dump() : std::string("a ") + v.type_name()) +
                       ", not an integer");
  const bool too_big = v.is_number_unsigned() &&
                       v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX);
  const std::int64_t x = too_big ? INT64_MAX : v.get<std::int64_t>();
  if (too_big || x < lo || x > hi)
    throw JsonIntError(std::string("field '") + what + "' is " + v.dump() + ", outside " +
                       std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<T>(x);
}

// An array of integers, each checked as JsonInt<int> does.
inline std::vector<int> JsonIntArray(const nlohmann::json& v, const char* what,
                                     std::int64_t lo = std::numeric_limits<int>::min(),
                                     std::int64_t hi = std::numeric_limits<int>::max()) {
  if (!v.is_array()) throw JsonIntError(std::string("field '") + what + "' is not an array");
  std::vector<int> out;
  out.reserve(v.size());
  for (const nlohmann::json& x : v) out.push_back(JsonInt<int>(x, what, lo, hi));
  return out;
}

}  // namespace keyanim::internal
