// RunScript (registry.h) on script files written for each test: what a line
// is (comments, blanks, ${var}), what an error says ("FILE:LINE: ..."), that
// the first error stops the script, and that `undo` / `redo` lines act on
// the caller's stack. The host's time records which lines ran.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "keyanim/plugin/api/host.h"
#include "keyanim/plugin/api/registry.h"
#include "move_time_command.h"
#include "test_data.h"

namespace keyanim::plugin {
namespace {

// setTime FRAME: undoable, no result (so it adds no message).
class SetTimeCommand : public testing::MoveTimeCommand {
 public:
  static Syntax MakeSyntax() {
    Syntax s;
    s.AddArg("frame", ArgType::kDouble, "the new time");
    return s;
  }
  Status DoIt(const ArgDatabase& args, Host& host) override {
    return MoveTo(host, std::stod(args.Arg(0)));
  }
};

// echo WORDS...: its words, space-joined, as one result line ending in '\n'.
class EchoCommand : public Command {
 public:
  static Syntax MakeSyntax() {
    Syntax s;
    s.AddArg("words", ArgType::kString, "text", false).AddArg("more", ArgType::kString, "", false);
    return s;
  }
  Status DoIt(const ArgDatabase& args, Host&) override {
    std::string text;
    for (int i = 0; i < args.NumArgs(); ++i) text += (i ? " " : "") + args.Arg(i);
    AppendResult(text);
    return Status::Ok();
  }
};

class RunScriptTest : public ::testing::Test {
 protected:
  RunScriptTest() : host_(&registry_) {
    CommandEntry set{"setTime", &CreateCommand<SetTimeCommand>, &SetTimeCommand::MakeSyntax, "",
                     false};
    CommandEntry echo{"echo", &CreateCommand<EchoCommand>, &EchoCommand::MakeSyntax, "", false};
    EXPECT_TRUE(registry_.RegisterCommand(set).ok());
    EXPECT_TRUE(registry_.RegisterCommand(echo).ok());
    dir_ = ::keyanim::testing::TempDir("scripts");
  }

  // Writes `text` to DIR/name and returns the path.
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream out(path, std::ios::binary);
    out << text;
    EXPECT_TRUE(out.good()) << path;
    return path;
  }

  std::vector<std::string> InfoMessages() const {
    std::vector<std::string> texts;
    for (const auto& [level, text] : host_.messages()) {
      EXPECT_EQ(level, MessageLevel::kInfo) << text;
      texts.push_back(text);
    }
    return texts;
  }

  Registry registry_;
  SceneHost host_;
  UndoStack undo_;
  std::string dir_;
};

TEST_F(RunScriptTest, SkipsCommentsAndBlankLinesAndReportsResults) {
  const std::string path = Write("ok.kas",
                                 "// a whole-line comment\n"
                                 "   // an indented one\n"
                                 "\n"
                                 "  \t \n"
                                 "setTime 3   // a trailing comment\n"
                                 "echo \"http://example.com//x\" // the URL stays\n"
                                 "echo two words\r\n"  // CRLF lines from Windows editors
                                 "setTime 5.5");       // no final newline
  Status s = RunScript(registry_, host_, path, &undo_);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(host_.CurrentTime(), 5.5);
  // One message per non-empty result, without the result's trailing '\n'.
  EXPECT_EQ(InfoMessages(), (std::vector<std::string>{"http://example.com//x", "two words"}));
  // Both setTime lines went on the stack, the echoes did not.
  ASSERT_TRUE(undo_.Undo(host_).ok());
  EXPECT_EQ(host_.CurrentTime(), 3.0);
  ASSERT_TRUE(undo_.Undo(host_).ok());
  EXPECT_EQ(host_.CurrentTime(), 0.0);
  EXPECT_FALSE(undo_.CanUndo());
}

TEST_F(RunScriptTest, SubstitutesVariables) {
  const std::string path = Write("vars.kas",
                                 "setTime ${frame}\n"
                                 "echo ${a}-${b} ${a}\n"
                                 "echo ${url}\n"  // substituted after comments are stripped
                                 "echo $5 {a}\n");
  const std::map<std::string, std::string> vars = {
      {"frame", "12"}, {"a", "x"}, {"b", "y"}, {"url", "a//b"}};
  Status s = RunScript(registry_, host_, path, nullptr, vars);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(host_.CurrentTime(), 12.0);
  EXPECT_EQ(InfoMessages(), (std::vector<std::string>{"x-y x", "a//b", "$5 {a}"}));
}

TEST_F(RunScriptTest, UndefinedVariableIsAnErrorNamingItAndTheLine) {
  const std::string path = Write("undefined.kas",
                                 "setTime 1\n"
                                 "setTime ${missing}\n"
                                 "setTime 3\n");
  Status s = RunScript(registry_, host_, path, nullptr, {{"other", "2"}});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(), path + ":2: undefined variable 'missing' (set it with -D missing=VALUE)");
  EXPECT_EQ(host_.CurrentTime(), 1.0);  // line 3 did not run

  const std::string open = Write("open.kas", "setTime ${frame\n");
  s = RunScript(registry_, host_, open);
  EXPECT_EQ(s.message(), open + ":1: unterminated ${ in the line");
}

TEST_F(RunScriptTest, TheFirstErrorStopsTheScriptAtItsLine) {
  const std::string path = Write("stop.kas",
                                 "setTime 1\n"
                                 "// comment lines count too\n"
                                 "setTime 2\n"
                                 "nope 3\n"
                                 "setTime 4\n");
  Status s = RunScript(registry_, host_, path, &undo_);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_EQ(s.message(), path + ":4: unknown command 'nope' (help lists the commands)");
  EXPECT_EQ(host_.CurrentTime(), 2.0);
  // What ran before the error stays undoable.
  ASSERT_TRUE(undo_.Undo(host_).ok());
  EXPECT_EQ(host_.CurrentTime(), 1.0);

  const std::string bad = Write("bad_arg.kas", "setTime 7\nsetTime abc\nsetTime 9\n");
  s = RunScript(registry_, host_, bad);
  EXPECT_EQ(s.message(), bad + ":2: setTime: frame expects a number, got 'abc'");
  EXPECT_EQ(host_.CurrentTime(), 7.0);
}

TEST_F(RunScriptTest, UndoAndRedoLinesActOnTheStack) {
  const std::string path = Write("undo.kas",
                                 "setTime 5\n"
                                 "setTime 9\n"
                                 "undo\n"
                                 "undo   // back to 0\n"
                                 "redo\n");
  Status s = RunScript(registry_, host_, path, &undo_);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(host_.CurrentTime(), 5.0);
  EXPECT_TRUE(undo_.CanUndo());
  ASSERT_TRUE(undo_.CanRedo());
  ASSERT_TRUE(undo_.Redo(host_).ok());
  EXPECT_EQ(host_.CurrentTime(), 9.0);
}

TEST_F(RunScriptTest, UndoErrors) {
  // Without a stack the host offers no undo.
  const std::string path = Write("undo_only.kas", "setTime 2\nundo\n");
  Status s = RunScript(registry_, host_, path);
  EXPECT_EQ(s.code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(s.message(), path + ":2: undo is not available in this host");
  EXPECT_EQ(host_.CurrentTime(), 2.0);

  const std::string empty = Write("redo.kas", "\nredo\n");
  s = RunScript(registry_, host_, empty, &undo_);
  EXPECT_EQ(s.message(), empty + ":2: nothing to redo");
}

TEST_F(RunScriptTest, MissingScriptNamesThePath) {
  const std::string path = dir_ + "/does_not_exist.kas";
  Status s = RunScript(registry_, host_, path);
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_EQ(s.message(), path + ": cannot open the script");
  EXPECT_TRUE(host_.messages().empty());
}

// An ifstream "opens" a folder on Linux and reads nothing: that must not pass
// as an empty script.
TEST_F(RunScriptTest, AFolderIsNotAScript) {
  Status s = RunScript(registry_, host_, dir_);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(), dir_ + ": is a folder, not a script");
}

// Every other line may end in ';' (MEL habit); undo and redo too.
TEST_F(RunScriptTest, UndoAndRedoTakeATrailingSemicolon) {
  const std::string path = Write("semicolon.kas", "setTime 5;\nsetTime 9;\nundo;\n");
  Status s = RunScript(registry_, host_, path, &undo_);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(host_.CurrentTime(), 5.0);
  ASSERT_TRUE(undo_.CanRedo());
}

TEST_F(RunScriptTest, AnEmptyScriptRunsNothing) {
  Status s = RunScript(registry_, host_, Write("empty.kas", "// nothing\n\n"), &undo_);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_FALSE(undo_.CanUndo());
  EXPECT_TRUE(host_.messages().empty());
  EXPECT_EQ(host_.CurrentTime(), 0.0);
}

}  // namespace
}  // namespace keyanim::plugin
