// The viewer's command console, without any GL: it runs command lines through
// the plugin registry on the viewer's host, keeps the undo queue of the
// commands that changed the scene, the scrollback (commands, results,
// messages, errors) and the input history. The ImGui window (viewer_app.cc)
// only draws it, so tests drive the same object the user types into.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "keyanim/base/status.h"
#include "keyanim/plugin/api/host.h"
#include "keyanim/plugin/api/registry.h"

namespace keyanim::viewer {

struct ConsoleLine {
  enum class Kind { kCommand, kResult, kInfo, kWarning, kError };
  Kind kind = Kind::kResult;
  std::string text;  // one line, no newline
};

class Console {
 public:
  // `registry` may be null (a viewer started without the plugin): every
  // command is then an error saying so. `host` must outlive the console.
  Console(const plugin::Registry* registry, plugin::Host& host);
  ~Console();  // clears the undo queue first (its commands may hold nodes)

  // Runs one line typed by the user: `undo`, `redo`, `clear` (the
  // scrollback), `help` (the console's words, then the registry's command
  // list) are the console's own, then the words of AddWord(); anything else
  // goes to plugin::Execute().
  // The line is echoed as a kCommand line and added to the history; the
  // command's result follows as kResult lines, its error as one kError line
  // "error: <message>". Undoable commands go on the undo queue (a new one
  // clears the redo side). Returns the command's status. Blank lines do nothing.
  Status Submit(const std::string& text);

  // A script file through plugin::RunScript (same syntax as `keyanim script`:
  // one command per line, `//` comments, `undo`/`redo`), its undoable
  // commands on this console's undo queue. Error: "FILE:LINE: message",
  // also shown as a kError line.
  Status RunScriptFile(const std::string& path);

  // A word of the console's owner for what is not the scene (the viewer's
  // display options, which are not undone): a line whose first word is
  // `name` runs `run` with the rest of the line (trimmed, "" when none). Its
  // result is shown as a kResult line, its error as one kError line
  // "error: <name>: <message>" and returned so. `help` lists `usage`.
  using Word = std::function<Result<std::string>(const std::string& args)>;
  void AddWord(const std::string& name, const std::string& usage, Word run);

  // Ctrl+Z / Ctrl+Shift+Z. Error when there is nothing to undo / redo (shown
  // as a kError line too).
  Status Undo();
  Status Redo();
  bool CanUndo() const { return undo_.CanUndo(); }
  bool CanRedo() const { return undo_.CanRedo(); }

  // Host messages (ViewerHost::Message) and anything else to show.
  void AddLine(ConsoleLine::Kind kind, const std::string& text);  // splits at '\n'
  const std::vector<ConsoleLine>& lines() const { return lines_; }
  void ClearLines() { lines_.clear(); }

  // Input history, oldest first (consecutive duplicates kept once).
  const std::vector<std::string>& history() const { return history_; }
  // Up / down arrow in the input line: the previous / next history entry,
  // starting from the newest; past the newest, Next() returns "".
  // Submit() resets the position to "after the newest".
  std::string HistoryPrev();
  std::string HistoryNext();

  // Incremented whenever the scene may have changed (a command ran, undo,
  // redo, a script), so the viewer knows to re-read the host.
  uint64_t scene_version() const { return scene_version_; }

  // The scrollback is capped (oldest lines dropped) at this many lines.
  static constexpr size_t kMaxLines = 5000;

 private:
  Status RunCommand(const std::string& text);
  void Help(const std::string& text);
  // Runs an AddWord() word when `text` starts with one; false otherwise.
  bool RunWord(const std::string& text, Status* status);

  struct OwnWord {
    std::string name, usage;
    Word run;
  };
  std::vector<OwnWord> words_;

  const plugin::Registry* registry_;
  plugin::Host& host_;
  plugin::UndoStack undo_;
  // The text of the undoable commands on each side of undo_, newest last;
  // "" for commands a script pushed (RunScript does not report them).
  std::vector<std::string> done_text_, undone_text_;
  std::vector<ConsoleLine> lines_;
  std::vector<std::string> history_;
  size_t history_pos_ = 0;  // == history_.size(): after the newest
  uint64_t scene_version_ = 0;
};

}  // namespace keyanim::viewer
