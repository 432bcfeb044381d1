#include "keyanim/viewer/console.h"

#include <sstream>

namespace keyanim::viewer {

namespace {

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r\n;");
  return s.substr(b, e - b + 1);
}

// The label of the newest entry of one side of the undo queue ("" when a
// script pushed it), moved to the other side.
std::string MoveLabel(std::vector<std::string>& from, std::vector<std::string>& to) {
  std::string label;
  if (!from.empty()) {
    label = std::move(from.back());
    from.pop_back();
  }
  to.push_back(label);
  return label;
}

}  // namespace

Console::Console(const plugin::Registry* registry, plugin::Host& host)
    : registry_(registry), host_(host) {}

Console::~Console() { undo_.Clear(); }

void Console::AddLine(ConsoleLine::Kind kind, const std::string& text) {
  std::istringstream in(text);
  std::string line;
  bool any = false;
  while (std::getline(in, line)) {
    lines_.push_back({kind, line});
    any = true;
  }
  if (!any) lines_.push_back({kind, ""});
  if (lines_.size() > kMaxLines)
    lines_.erase(lines_.begin(), lines_.begin() + (lines_.size() - kMaxLines));
}

Status Console::Submit(const std::string& raw) {
  const std::string text = Trim(raw);
  history_pos_ = history_.size();
  if (text.empty()) return Status::Ok();
  if (history_.empty() || history_.back() != text) history_.push_back(text);
  history_pos_ = history_.size();
  if (text == "clear") {
    ClearLines();
    return Status::Ok();
  }
  AddLine(ConsoleLine::Kind::kCommand, "> " + text);
  if (text == "undo") return Undo();
  if (text == "redo") return Redo();
  if (text == "help") {
    Help(text);
    return Status::Ok();
  }
  Status status;
  if (RunWord(text, &status)) return status;
  return RunCommand(text);
}

void Console::AddWord(const std::string& name, const std::string& usage, Word run) {
  words_.push_back({name, usage, std::move(run)});
}

bool Console::RunWord(const std::string& text, Status* status) {
  const size_t end = text.find_first_of(" \t");
  const std::string first = text.substr(0, end);
  for (const OwnWord& w : words_) {
    if (w.name != first) continue;
    Result<std::string> done = w.run(end == std::string::npos ? "" : Trim(text.substr(end)));
    if (done.ok()) {
      if (!done->empty()) AddLine(ConsoleLine::Kind::kResult, *done);
      *status = Status::Ok();
    } else {
      *status = done.status().WithContext(w.name);
      AddLine(ConsoleLine::Kind::kError, "error: " + status->message());
    }
    return true;
  }
  return false;
}

void Console::Help(const std::string& text) {
  AddLine(ConsoleLine::Kind::kResult,
          "console: undo, redo (also Ctrl+Z / Ctrl+Shift+Z outside the input line), clear, "
          "help, help NAME; up/down recall earlier lines");
  for (const OwnWord& w : words_) AddLine(ConsoleLine::Kind::kResult, "viewer: " + w.usage);
  if (registry_ == nullptr) return;
  Result<std::unique_ptr<plugin::Command>> help = plugin::Execute(*registry_, host_, text);
  if (help.ok() && !(*help)->result().empty())
    AddLine(ConsoleLine::Kind::kResult, (*help)->result());
}

Status Console::RunCommand(const std::string& text) {
  if (registry_ == nullptr) {
    const Status s = FailedPrecondition(text + ": no command registry (the plugin is not loaded)");
    AddLine(ConsoleLine::Kind::kError, "error: " + s.message());
    return s;
  }
  ++scene_version_;  // a failed command leaves the scene as it was, but re-reading is cheap
  Result<std::unique_ptr<plugin::Command>> done = plugin::Execute(*registry_, host_, text);
  if (!done.ok()) {
    AddLine(ConsoleLine::Kind::kError, "error: " + done.status().message());
    return done.status();
  }
  std::unique_ptr<plugin::Command> command = std::move(*done);
  if (!command->result().empty()) AddLine(ConsoleLine::Kind::kResult, command->result());
  if (command->IsUndoable()) {
    undo_.Push(std::move(command));
    done_text_.push_back(text);
    undone_text_.clear();
  }
  return Status::Ok();
}

Status Console::RunScriptFile(const std::string& path) {
  AddLine(ConsoleLine::Kind::kCommand, "> script " + path);
  if (registry_ == nullptr) {
    const Status s = FailedPrecondition(path + ": no command registry (the plugin is not loaded)");
    AddLine(ConsoleLine::Kind::kError, "error: " + s.message());
    return s;
  }
  ++scene_version_;
  const Status s = plugin::RunScript(*registry_, host_, path, &undo_);
  // The script pushed (and maybe undid) commands it does not name: the
  // labels no longer match the queue's entries.
  done_text_.clear();
  undone_text_.clear();
  if (!s.ok()) AddLine(ConsoleLine::Kind::kError, "error: " + s.message());
  return s;
}

Status Console::Undo() {
  const Status s = undo_.Undo(host_);
  if (!s.ok()) {
    AddLine(ConsoleLine::Kind::kError, "error: undo: " + s.message());
    return s;
  }
  ++scene_version_;
  const std::string label = MoveLabel(done_text_, undone_text_);
  AddLine(ConsoleLine::Kind::kInfo, "undo: " + (label.empty() ? "(a script's command)" : label));
  return s;
}

Status Console::Redo() {
  const Status s = undo_.Redo(host_);
  if (!s.ok()) {
    AddLine(ConsoleLine::Kind::kError, "error: redo: " + s.message());
    return s;
  }
  ++scene_version_;
  const std::string label = MoveLabel(undone_text_, done_text_);
  AddLine(ConsoleLine::Kind::kInfo, "redo: " + (label.empty() ? "(a script's command)" : label));
  return s;
}

std::string Console::HistoryPrev() {
  if (history_.empty()) return "";
  if (history_pos_ > 0) --history_pos_;
  return history_[history_pos_];
}

std::string Console::HistoryNext() {
  if (history_pos_ < history_.size()) ++history_pos_;
  return history_pos_ < history_.size() ? history_[history_pos_] : "";
}

}  // namespace keyanim::viewer
