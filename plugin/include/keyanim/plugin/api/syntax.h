// The declaration of a command's arguments, in the shape of Maya's MSyntax:
// flags with a short and a long name ("-c" / "-count") and a type, flags that
// may be given several times, and positional arguments. One Syntax serves
// every host: the batch host builds its argv parser (and its --help) from it,
// `keyanim exec` / `script` and the viewer console parse Maya-style text with
// ParseArguments() (arg_database.h).
#pragma once

#include <string>
#include <vector>

namespace keyanim::plugin {

enum class ArgType {
  kBool,    // a flag that takes no value (its presence is the value)
  kInt,     // 32-bit signed
  kDouble,  // finite
  kString,
  kIntList,     // comma- or space-separated ints on one value ("3,17,40,52"); as a
                // positional argument: every remaining token
  kStringList,  // the same for strings ("exact,own")
};

// The word help shows for a value of this type: "INT", "FLOAT", "TEXT",
// "INT,...", "TEXT,..."; "" for kBool (a flag without a value).
const char* ArgTypeName(ArgType type);

struct FlagSpec {
  std::string short_name;  // without the dash, e.g. "c"; may be empty
  std::string long_name;   // without dashes, e.g. "count"; never empty; the
                           // argv host spells it "--count", Maya-style text "-count"
  ArgType type = ArgType::kBool;
  std::string help;
  std::string default_value;         // as text, shown in help; empty = none
  std::vector<std::string> choices;  // non-empty: the value must be one of these
  bool required = false;
  bool multi_use = false;  // may be given several times; each use is kept, in order
};

// A FlagSpec in one expression (designated initialisers are C++20, and
// aggregate initialisation trips -Wmissing-field-initializers).
FlagSpec MakeFlag(const std::string& short_name, const std::string& long_name, ArgType type,
                  const std::string& help, const std::string& default_value = "",
                  std::vector<std::string> choices = {});

struct ArgSpec {
  std::string name;  // shown in usage, e.g. "model"
  ArgType type = ArgType::kString;
  std::string help;
  bool required = true;
};

class Syntax {
 public:
  // Each returns *this so that a syntax creator reads as a list.
  Syntax& AddFlag(FlagSpec flag);
  Syntax& AddFlag(const std::string& short_name, const std::string& long_name, ArgType type,
                  const std::string& help, const std::string& default_value = "");
  Syntax& AddArg(ArgSpec arg);
  Syntax& AddArg(const std::string& name, ArgType type, const std::string& help,
                 bool required = true);
  Syntax& SetDescription(std::string one_line) {
    description_ = std::move(one_line);
    return *this;
  }

  const std::vector<FlagSpec>& flags() const { return flags_; }
  const std::vector<ArgSpec>& args() const { return args_; }
  const std::string& description() const { return description_; }
  // The flag with this short or long name (no dashes), or nullptr.
  const FlagSpec* FindFlag(const std::string& name) const;
  // "name [-c|-count INT] ... ARG..." plus one line per flag: what every
  // host prints for `help NAME`.
  std::string Usage(const std::string& command_name) const;

 private:
  std::vector<FlagSpec> flags_;
  std::vector<ArgSpec> args_;
  std::string description_;
};

}  // namespace keyanim::plugin
