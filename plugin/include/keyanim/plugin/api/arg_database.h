// Parsed arguments, in the shape of Maya's MArgDatabase: flags by long name,
// positional arguments by index, each use of a multi-use flag kept in order.
// Values are checked against the Syntax when parsed (type, choices, required),
// so a command's DoIt() reads them without re-validating their form.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/plugin/api/syntax.h"

namespace keyanim::plugin {

class ArgDatabase {
 public:
  // Flags are addressed by long name (no dashes). Unset flags return the
  // FlagSpec's default_value (parsed), else 0 / "" / {}.
  bool IsFlagSet(const std::string& long_name) const;
  int FlagUses(const std::string& long_name) const;  // 0 when unset
  bool GetBool(const std::string& long_name) const;
  int GetInt(const std::string& long_name, int use = 0) const;
  double GetDouble(const std::string& long_name, int use = 0) const;
  std::string GetString(const std::string& long_name, int use = 0) const;
  std::vector<int> GetIntList(const std::string& long_name, int use = 0) const;
  std::vector<std::string> GetStringList(const std::string& long_name, int use = 0) const;

  int NumArgs() const { return static_cast<int>(args_.size()); }
  const std::string& Arg(int i) const { return args_[i]; }
  std::vector<int> ArgIntList(int i) const;             // a kIntList positional (all its tokens)
  std::vector<std::string> ArgStringList(int i) const;  // a kStringList positional

  // Building (parsers only): values as text, already checked.
  void SetFlag(const std::string& long_name, std::string value);  // appends a use
  void AddArg(std::string value);
  // Copies the flags' defaults from `syntax` (nullptr: none): the database
  // keeps no pointer to it, so a temporary Syntax is fine.
  void SetSyntax(const Syntax* syntax);

 private:
  std::map<std::string, std::string> defaults_;  // long name -> default_value
  std::map<std::string, std::vector<std::string>> flags_;
  std::vector<std::string> args_;
};

// Splits Maya-style command text into tokens: whitespace separates, "double
// quotes" group (with \" and \\ escapes), a trailing ';' is dropped.
// Error: an unterminated quote, named with its column.
Result<std::vector<std::string>> TokenizeCommandLine(const std::string& text);

// Parses `tokens` (the command name excluded) against `syntax`: "-c 4",
// "-count 4" and "--count 4" and "--count=4" are the same flag; a kBool flag
// takes no value; a kIntList flag takes one value ("1,5,9") or, when given
// as "-keys 1 5 9", every following integer token. Errors name the command
// and the flag: "keys: -count expects an integer, got 'four'", unknown flags,
// missing values, values outside `choices`, missing required flags/args and
// extra positional arguments.
Result<ArgDatabase> ParseArguments(const std::string& command_name, const Syntax& syntax,
                                   const std::vector<std::string>& tokens);

}  // namespace keyanim::plugin
