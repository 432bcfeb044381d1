#include "keyanim/plugin/api/syntax.h"

#include <sstream>

namespace keyanim::plugin {

const char* ArgTypeName(ArgType type) {
  switch (type) {
    case ArgType::kBool:
      return "";
    case ArgType::kInt:
      return "INT";
    case ArgType::kDouble:
      return "FLOAT";
    case ArgType::kString:
      return "TEXT";
    case ArgType::kIntList:
      return "INT,...";
    case ArgType::kStringList:
      return "TEXT,...";
  }
  return "";
}

namespace {

std::string FlagNames(const FlagSpec& flag) {
  std::string names;
  if (!flag.short_name.empty()) names = "-" + flag.short_name + "|";
  return names + "-" + flag.long_name;
}

}  // namespace

Syntax& Syntax::AddFlag(FlagSpec flag) {
  flags_.push_back(std::move(flag));
  return *this;
}

FlagSpec MakeFlag(const std::string& short_name, const std::string& long_name, ArgType type,
                  const std::string& help, const std::string& default_value,
                  std::vector<std::string> choices) {
  FlagSpec flag;
  flag.short_name = short_name;
  flag.long_name = long_name;
  flag.type = type;
  flag.help = help;
  flag.default_value = default_value;
  flag.choices = std::move(choices);
  return flag;
}

Syntax& Syntax::AddFlag(const std::string& short_name, const std::string& long_name, ArgType type,
                        const std::string& help, const std::string& default_value) {
  return AddFlag(MakeFlag(short_name, long_name, type, help, default_value));
}

Syntax& Syntax::AddArg(ArgSpec arg) {
  args_.push_back(std::move(arg));
  return *this;
}

Syntax& Syntax::AddArg(const std::string& name, ArgType type, const std::string& help,
                       bool required) {
  ArgSpec arg;
  arg.name = name;
  arg.type = type;
  arg.help = help;
  arg.required = required;
  return AddArg(std::move(arg));
}

const FlagSpec* Syntax::FindFlag(const std::string& name) const {
  if (name.empty()) return nullptr;
  // Long names first: a long name may equal another flag's short name.
  for (const FlagSpec& flag : flags_) {
    if (flag.long_name == name) return &flag;
  }
  for (const FlagSpec& flag : flags_) {
    if (flag.short_name == name) return &flag;
  }
  return nullptr;
}

std::string Syntax::Usage(const std::string& command_name) const {
  std::ostringstream out;
  out << command_name;
  for (const FlagSpec& flag : flags_) {
    const std::string word = ArgTypeName(flag.type);
    out << (flag.required ? " " : " [") << FlagNames(flag);
    if (!word.empty()) out << " " << word;
    if (!flag.required) out << "]";
    if (flag.multi_use) out << "...";
  }
  for (const ArgSpec& arg : args_) {
    const bool list = arg.type == ArgType::kIntList || arg.type == ArgType::kStringList;
    out << " " << (arg.required ? "" : "[") << arg.name << (list ? "..." : "")
        << (arg.required ? "" : "]");
  }
  out << "\n";
  if (!description_.empty()) out << "  " << description_ << "\n";
  for (const ArgSpec& arg : args_) {
    out << "  " << arg.name << ": " << arg.help << "\n";
  }
  for (const FlagSpec& flag : flags_) {
    out << "  " << FlagNames(flag);
    const std::string word = ArgTypeName(flag.type);
    if (!word.empty()) out << " " << word;
    out << ": " << flag.help;
    if (!flag.choices.empty()) {
      out << " (";
      for (size_t i = 0; i < flag.choices.size(); ++i) {
        out << (i ? "|" : "") << flag.choices[i];
      }
      out << ")";
    }
    if (!flag.default_value.empty()) out << " [default " << flag.default_value << "]";
    if (flag.required) out << " (required)";
    if (flag.multi_use) out << " (may be repeated)";
    out << "\n";
  }
  return out.str();
}

}  // namespace keyanim::plugin
