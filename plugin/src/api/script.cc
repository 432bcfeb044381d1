// RunScript (registry.h): the batch host's `keyanim script FILE` and the
// viewer's "source" both run scripts through this one loop.
#include <filesystem>
#include <fstream>

#include "keyanim/plugin/api/registry.h"

namespace keyanim::plugin {
namespace {

// The line without its `//` comment; a `//` inside "quotes" (a URL, a path)
// is text, not a comment.
std::string StripComment(const std::string& line) {
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\' && quoted && i + 1 < line.size()) {
      ++i;
    } else if (line[i] == '"') {
      quoted = !quoted;
    } else if (!quoted && line[i] == '/' && i + 1 < line.size() && line[i + 1] == '/') {
      return line.substr(0, i);
    }
  }
  return line;
}

std::string Trim(const std::string& text) {
  const char* space = " \t\r\n";
  const size_t begin = text.find_first_not_of(space);
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(space) - begin + 1);
}

Result<std::string> Substitute(const std::string& line,
                               const std::map<std::string, std::string>& variables) {
  std::string out;
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] != '$' || i + 1 >= line.size() || line[i + 1] != '{') {
      out += line[i];
      continue;
    }
    const size_t close = line.find('}', i + 2);
    if (close == std::string::npos) return InvalidArgument("unterminated ${ in the line");
    const std::string name = line.substr(i + 2, close - i - 2);
    auto it = variables.find(name);
    if (it == variables.end()) {
      return InvalidArgument("undefined variable '" + name + "' (set it with -D " + name +
                             "=VALUE)");
    }
    out += it->second;
    i = close;
  }
  return out;
}

// One non-empty, comment-free line.
Status RunLine(const Registry& registry, Host& host, const std::string& line, UndoStack* undo) {
  if (line == "undo" || line == "redo" || line == "undo;" || line == "redo;") {
    if (undo == nullptr) return FailedPrecondition(line + " is not available in this host");
    return line.compare(0, 4, "undo") == 0 ? undo->Undo(host) : undo->Redo(host);
  }
  KEYANIM_ASSIGN_OR_RETURN(std::unique_ptr<Command> command, Execute(registry, host, line));
  std::string result = command->result();
  if (!result.empty() && result.back() == '\n') result.pop_back();
  if (!result.empty()) host.Message(MessageLevel::kInfo, result);
  if (undo != nullptr) undo->Push(std::move(command));
  return Status::Ok();
}

}  // namespace

Status RunScript(const Registry& registry, Host& host, const std::string& path, UndoStack* undo,
                 const std::map<std::string, std::string>& variables) {
  std::error_code ec;
  // An ifstream opens a directory on Linux and reads nothing: say so instead.
  if (std::filesystem::is_directory(path, ec))
    return InvalidArgument(path + ": is a folder, not a script");
  std::ifstream in(path);
  if (!in) return NotFound(path + ": cannot open the script");
  std::string raw;
  for (int number = 1; std::getline(in, raw); ++number) {
    const std::string where = path + ":" + std::to_string(number);
    const std::string line = Trim(StripComment(raw));
    if (line.empty()) continue;
    Result<std::string> text = Substitute(line, variables);
    if (!text.ok()) return text.status().WithContext(where);
    KEYANIM_RETURN_IF_ERROR(RunLine(registry, host, *text, undo).WithContext(where));
  }
  if (in.bad()) return IoError(path + ": read error");
  return Status::Ok();
}

}  // namespace keyanim::plugin
