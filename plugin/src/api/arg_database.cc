#include "keyanim/plugin/api/arg_database.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace keyanim::plugin {
namespace {

bool IsListType(ArgType type) { return type == ArgType::kIntList || type == ArgType::kStringList; }

// Splits a list value on commas and whitespace, dropping empty pieces.
std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  for (char c : text) {
    if (c == ',' || c == ' ' || c == '\t' || c == '\n') {
      if (!item.empty()) items.push_back(item);
      item.clear();
    } else {
      item += c;
    }
  }
  if (!item.empty()) items.push_back(item);
  return items;
}

bool ParseInt(const std::string& text, int* value) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max()) {
    return false;
  }
  *value = static_cast<int>(v);
  return true;
}

bool ParseDouble(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

// kBool values given as "--flag=VALUE" (and stored uses): "0", "false",
// "no", "off" are false, everything else true.
bool BoolText(const std::string& text) {
  return !(text == "0" || text == "false" || text == "no" || text == "off");
}

std::vector<int> IntsOf(const std::string& text) {
  std::vector<int> values;
  for (const std::string& item : SplitList(text)) {
    int v = 0;
    if (ParseInt(item, &v)) values.push_back(v);
  }
  return values;
}

const char* Expected(ArgType type) {
  switch (type) {
    case ArgType::kBool:
      return "no value";
    case ArgType::kInt:
      return "an integer";
    case ArgType::kDouble:
      return "a number";
    case ArgType::kString:
      return "a value";
    case ArgType::kIntList:
      return "a list of integers";
    case ArgType::kStringList:
      return "a list of values";
  }
  return "a value";
}

std::string JoinChoices(const std::vector<std::string>& choices) {
  std::string text;
  for (const std::string& c : choices) text += (text.empty() ? "" : "|") + c;
  return text;
}

// Checks one value (a flag's or a positional's, named by `what`) against its
// type and choices; returns it normalised (lists comma-joined).
Result<std::string> CheckValue(const std::string& command, const std::string& what, ArgType type,
                               const std::vector<std::string>& choices, const std::string& text) {
  const std::string prefix = command + ": " + what + " expects " + Expected(type);
  std::vector<std::string> items =
      IsListType(type) ? SplitList(text) : std::vector<std::string>{text};
  if (IsListType(type) && items.empty()) return InvalidArgument(prefix + ", got '" + text + "'");
  std::string normalised;
  for (const std::string& item : items) {
    int i = 0;
    double d = 0;
    if ((type == ArgType::kInt || type == ArgType::kIntList) && !ParseInt(item, &i)) {
      return InvalidArgument(prefix + ", got '" + item + "'");
    }
    if (type == ArgType::kDouble && !ParseDouble(item, &d)) {
      return InvalidArgument(prefix + ", got '" + item + "'");
    }
    if (!choices.empty()) {
      bool found = false;
      for (const std::string& c : choices) found = found || c == item;
      if (!found) {
        return InvalidArgument(command + ": " + what + " must be one of " + JoinChoices(choices) +
                               ", got '" + item + "'");
      }
    }
    normalised += (normalised.empty() ? "" : ",") + item;
  }
  return IsListType(type) ? normalised : text;
}

// "-5", "-.5", "-" and "" are values, not flags.
bool LooksLikeFlag(const std::string& token) {
  if (token.size() < 2 || token[0] != '-') return false;
  const char c = token[1];
  return !((c >= '0' && c <= '9') || c == '.');
}

bool IsIntToken(const std::string& token) {
  int v = 0;
  return ParseInt(token, &v);
}

}  // namespace

// ---------------------------------------------------------------- database

bool ArgDatabase::IsFlagSet(const std::string& long_name) const {
  return flags_.count(long_name) > 0;
}

int ArgDatabase::FlagUses(const std::string& long_name) const {
  auto it = flags_.find(long_name);
  return it == flags_.end() ? 0 : static_cast<int>(it->second.size());
}

void ArgDatabase::SetSyntax(const Syntax* syntax) {
  defaults_.clear();
  if (syntax == nullptr) return;
  for (const FlagSpec& f : syntax->flags()) defaults_[f.long_name] = f.default_value;
}

// The text of one use, or the syntax default when the flag (or that use) is absent.
static std::string ValueText(const std::map<std::string, std::vector<std::string>>& flags,
                             const std::map<std::string, std::string>& defaults,
                             const std::string& long_name, int use) {
  auto it = flags.find(long_name);
  if (it != flags.end() && use >= 0 && use < static_cast<int>(it->second.size())) {
    return it->second[use];
  }
  auto d = defaults.find(long_name);
  return d == defaults.end() ? "" : d->second;
}

bool ArgDatabase::GetBool(const std::string& long_name) const {
  const int uses = FlagUses(long_name);
  const std::string text = ValueText(flags_, defaults_, long_name, uses > 0 ? uses - 1 : 0);
  return !text.empty() && BoolText(text);
}

int ArgDatabase::GetInt(const std::string& long_name, int use) const {
  int v = 0;
  return ParseInt(ValueText(flags_, defaults_, long_name, use), &v) ? v : 0;
}

double ArgDatabase::GetDouble(const std::string& long_name, int use) const {
  double v = 0;
  return ParseDouble(ValueText(flags_, defaults_, long_name, use), &v) ? v : 0.0;
}

std::string ArgDatabase::GetString(const std::string& long_name, int use) const {
  return ValueText(flags_, defaults_, long_name, use);
}

std::vector<int> ArgDatabase::GetIntList(const std::string& long_name, int use) const {
  return IntsOf(ValueText(flags_, defaults_, long_name, use));
}

std::vector<std::string> ArgDatabase::GetStringList(const std::string& long_name, int use) const {
  return SplitList(ValueText(flags_, defaults_, long_name, use));
}

std::vector<int> ArgDatabase::ArgIntList(int i) const { return IntsOf(args_[i]); }

std::vector<std::string> ArgDatabase::ArgStringList(int i) const { return SplitList(args_[i]); }

void ArgDatabase::SetFlag(const std::string& long_name, std::string value) {
  flags_[long_name].push_back(std::move(value));
}

void ArgDatabase::AddArg(std::string value) { args_.push_back(std::move(value)); }

// --------------------------------------------------------------- tokenizer

Result<std::vector<std::string>> TokenizeCommandLine(const std::string& text) {
  std::vector<std::string> tokens;
  std::string token;
  bool in_token = false;
  bool last_char_quoted = false;  // a ';' inside quotes is kept
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (in_token) tokens.push_back(token);
      token.clear();
      in_token = false;
      continue;
    }
    in_token = true;
    if (c != '"') {
      token += c;
      last_char_quoted = false;
      continue;
    }
    const size_t open = i;
    bool closed = false;
    for (++i; i < text.size(); ++i) {
      if (text[i] == '\\' && i + 1 < text.size() && (text[i + 1] == '"' || text[i + 1] == '\\')) {
        token += text[++i];
      } else if (text[i] == '"') {
        closed = true;
        break;
      } else {
        token += text[i];
      }
    }
    if (!closed) {
      return InvalidArgument("unterminated quote starting at column " + std::to_string(open + 1));
    }
    last_char_quoted = true;
  }
  if (in_token) tokens.push_back(token);
  if (!tokens.empty() && !last_char_quoted && !tokens.back().empty() &&
      tokens.back().back() == ';') {
    tokens.back().pop_back();
    if (tokens.back().empty()) tokens.pop_back();
  }
  return tokens;
}

// ------------------------------------------------------------------ parser

namespace {

struct ParseState {
  const std::string& command;
  const Syntax& syntax;
  const std::vector<std::string>& tokens;
  ArgDatabase db;
  std::vector<std::string> positionals;
};

// Handles tokens[*i], a flag; advances *i past its value(s).
Status ParseFlag(ParseState& s, size_t* i) {
  const std::string& token = s.tokens[*i];
  std::string name = token.substr(token[1] == '-' ? 2 : 1);
  std::string inline_value;
  const size_t eq = name.find('=');
  const bool has_inline = eq != std::string::npos;
  if (has_inline) {
    inline_value = name.substr(eq + 1);
    name = name.substr(0, eq);
  }
  const FlagSpec* flag = s.syntax.FindFlag(name);
  if (flag == nullptr) return InvalidArgument(s.command + ": unknown flag '" + token + "'");
  // Errors spell the flag the way this host's users write it: "--count" on
  // the argv host, "-count" in Maya-style text (for "-c" too: the long name says more).
  const std::string spelled = (token[1] == '-' ? "--" : "-") + flag->long_name;
  if (!flag->multi_use && s.db.IsFlagSet(flag->long_name)) {
    return InvalidArgument(s.command + ": " + spelled + " given more than once");
  }
  if (flag->type == ArgType::kBool) {
    s.db.SetFlag(flag->long_name, has_inline ? (BoolText(inline_value) ? "1" : "0") : "1");
    return Status::Ok();
  }
  std::string value;
  if (has_inline) {
    value = inline_value;
  } else if (*i + 1 < s.tokens.size() && !LooksLikeFlag(s.tokens[*i + 1])) {
    value = s.tokens[++*i];
  } else {
    return InvalidArgument(s.command + ": " + spelled + " expects " + Expected(flag->type) +
                           ", got nothing");
  }
  // "-keys 1 5 9": the integers after the first value belong to the list.
  if (flag->type == ArgType::kIntList && !has_inline) {
    while (*i + 1 < s.tokens.size() && IsIntToken(s.tokens[*i + 1])) value += "," + s.tokens[++*i];
  }
  KEYANIM_ASSIGN_OR_RETURN(std::string checked,
                           CheckValue(s.command, spelled, flag->type, flag->choices, value));
  s.db.SetFlag(flag->long_name, std::move(checked));
  return Status::Ok();
}

Status AssignPositionals(ParseState& s) {
  const std::vector<ArgSpec>& specs = s.syntax.args();
  size_t next = 0;
  for (const ArgSpec& spec : specs) {
    if (next >= s.positionals.size()) {
      if (spec.required) {
        return InvalidArgument(s.command + ": missing argument " + spec.name);
      }
      break;
    }
    std::string value = s.positionals[next++];
    if (IsListType(spec.type)) {
      while (next < s.positionals.size()) value += "," + s.positionals[next++];
    }
    KEYANIM_ASSIGN_OR_RETURN(std::string checked,
                             CheckValue(s.command, spec.name, spec.type, {}, value));
    s.db.AddArg(std::move(checked));
  }
  if (next < s.positionals.size()) {
    return InvalidArgument(s.command + ": unexpected argument '" + s.positionals[next] + "'");
  }
  return Status::Ok();
}

}  // namespace

Result<ArgDatabase> ParseArguments(const std::string& command_name, const Syntax& syntax,
                                   const std::vector<std::string>& tokens) {
  ParseState s{command_name, syntax, tokens, ArgDatabase(), {}};
  s.db.SetSyntax(&syntax);
  bool only_positionals = false;
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (!only_positionals && tokens[i] == "--") {
      only_positionals = true;
    } else if (!only_positionals && LooksLikeFlag(tokens[i])) {
      KEYANIM_RETURN_IF_ERROR(ParseFlag(s, &i));
    } else {
      s.positionals.push_back(tokens[i]);
    }
  }
  for (const FlagSpec& flag : syntax.flags()) {
    if (flag.required && !s.db.IsFlagSet(flag.long_name)) {
      return InvalidArgument(command_name + ": missing required flag -" + flag.long_name);
    }
  }
  KEYANIM_RETURN_IF_ERROR(AssignPositionals(s));
  return std::move(s.db);
}

}  // namespace keyanim::plugin
