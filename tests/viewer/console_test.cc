// The viewer's console without a window: commands run through the registry
// on the viewer's host, undo/redo restore the scene, errors are one line,
// the history walks back and forth.
#include "keyanim/viewer/console.h"

#include <gtest/gtest.h>

#include <fstream>

#include "keyanim/plugin/api/registry.h"
#include "keyanim/viewer/viewer_host.h"
#include "move_time_command.h"
#include "test_data.h"

namespace keyanim::viewer {
namespace {

using plugin::ArgDatabase;
using plugin::ArgType;
using plugin::Host;
using plugin::Syntax;
using Kind = ConsoleLine::Kind;

// tsTime -t F: sets the host's time, undoable (the shape of kaCurrentTime).
class TimeCommand : public testing::MoveTimeCommand {
 public:
  static Syntax MakeSyntax() {
    Syntax s;
    s.AddFlag("t", "time", ArgType::kDouble, "the new time, frames");
    return s;
  }
  Status DoIt(const ArgDatabase& args, Host& host) override {
    return MoveTo(host, args.GetDouble("time"));
  }
};

// tsEcho: not undoable; a two-line result and a warning through the host.
class EchoCommand : public plugin::Command {
 public:
  static Syntax MakeSyntax() { return Syntax(); }
  Status DoIt(const ArgDatabase&, Host& host) override {
    host.Message(plugin::MessageLevel::kWarning, "echo warns");
    SetResult("first\nsecond\n");
    return Status::Ok();
  }
};

// tsFail: always an error, and must leave the scene alone.
class FailCommand : public plugin::Command {
 public:
  static Syntax MakeSyntax() { return Syntax(); }
  Status DoIt(const ArgDatabase&, Host&) override {
    return InvalidArgument("clip.mp4: no such file");
  }
};

class ConsoleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Add("tsTime", &plugin::CreateCommand<TimeCommand>, &TimeCommand::MakeSyntax);
    Add("tsEcho", &plugin::CreateCommand<EchoCommand>, &EchoCommand::MakeSyntax);
    Add("tsFail", &plugin::CreateCommand<FailCommand>, &FailCommand::MakeSyntax);
    host_.SetMessageSink([this](plugin::MessageLevel level, const std::string& text) {
      console_.AddLine(level == plugin::MessageLevel::kWarning ? Kind::kWarning : Kind::kInfo,
                       text);
    });
  }
  void Add(const std::string& name, plugin::CommandCreator create, plugin::SyntaxCreator syntax) {
    plugin::CommandEntry e;
    e.name = name;
    e.create = create;
    e.syntax = syntax;
    ASSERT_TRUE(registry_.RegisterCommand(e).ok());
  }
  const ConsoleLine& Last() const { return console_.lines().back(); }

  plugin::Registry registry_;
  ViewerHost host_{&registry_};
  Console console_{&registry_, host_};
};

TEST_F(ConsoleTest, UndoAndRedoRestoreTheTime) {
  ASSERT_TRUE(console_.Submit("tsTime -t 12").ok());
  EXPECT_EQ(host_.CurrentTime(), 12);
  ASSERT_TRUE(console_.Submit("tsTime -time 30.5").ok());
  EXPECT_EQ(host_.CurrentTime(), 30.5);
  EXPECT_TRUE(console_.CanUndo());
  EXPECT_FALSE(console_.CanRedo());

  ASSERT_TRUE(console_.Submit("undo").ok());  // typed
  EXPECT_EQ(host_.CurrentTime(), 12);
  EXPECT_EQ(Last().text, "undo: tsTime -time 30.5");
  ASSERT_TRUE(console_.Undo().ok());  // Ctrl+Z
  EXPECT_EQ(host_.CurrentTime(), 0);
  EXPECT_FALSE(console_.CanUndo());
  ASSERT_TRUE(console_.Redo().ok());  // Ctrl+Shift+Z
  EXPECT_EQ(host_.CurrentTime(), 12);
  EXPECT_EQ(Last().text, "redo: tsTime -t 12");
  ASSERT_TRUE(console_.Submit("redo").ok());
  EXPECT_EQ(host_.CurrentTime(), 30.5);
  EXPECT_FALSE(console_.CanRedo());
}

TEST_F(ConsoleTest, ANewCommandClearsTheRedoSide) {
  ASSERT_TRUE(console_.Submit("tsTime -t 5").ok());
  ASSERT_TRUE(console_.Submit("tsTime -t 7").ok());
  ASSERT_TRUE(console_.Undo().ok());
  EXPECT_TRUE(console_.CanRedo());
  ASSERT_TRUE(console_.Submit("tsTime -t 9").ok());
  EXPECT_FALSE(console_.CanRedo());
  EXPECT_FALSE(console_.Redo().ok());
  EXPECT_EQ(host_.CurrentTime(), 9);
  ASSERT_TRUE(console_.Undo().ok());
  EXPECT_EQ(host_.CurrentTime(), 5);
}

TEST_F(ConsoleTest, ErrorsAreOneLineAndChangeNothing) {
  ASSERT_TRUE(console_.Submit("tsTime -t 3").ok());
  const size_t before = console_.lines().size();
  const Status s = console_.Submit("tsFail");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("clip.mp4: no such file"), std::string::npos) << s.message();
  ASSERT_EQ(console_.lines().size(), before + 2);  // the echo, then the error
  EXPECT_EQ(console_.lines()[before].kind, Kind::kCommand);
  EXPECT_EQ(console_.lines()[before].text, "> tsFail");
  EXPECT_EQ(Last().kind, Kind::kError);
  EXPECT_EQ(Last().text, "error: " + s.message());
  EXPECT_EQ(Last().text.find('\n'), std::string::npos);
  EXPECT_EQ(host_.CurrentTime(), 3);

  // A parse error and an unknown command: one error line each.
  for (const std::string bad : {"tsTime -t four", "noSuchCommand -x 1"}) {
    const size_t n = console_.lines().size();
    EXPECT_FALSE(console_.Submit(bad).ok()) << bad;
    EXPECT_EQ(console_.lines().size(), n + 2) << bad;
    EXPECT_EQ(Last().kind, Kind::kError) << bad;
  }
  EXPECT_EQ(host_.CurrentTime(), 3);
  // Nothing failed went on the undo queue: one undo empties it.
  ASSERT_TRUE(console_.Undo().ok());
  EXPECT_EQ(host_.CurrentTime(), 0);
  const Status none = console_.Submit("undo");
  EXPECT_FALSE(none.ok());
  EXPECT_EQ(Last().kind, Kind::kError);
}

TEST_F(ConsoleTest, ResultsAndMessagesReachTheScrollback) {
  ASSERT_TRUE(console_.Submit("tsEcho").ok());
  const auto& l = console_.lines();
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0].text, "> tsEcho");
  EXPECT_EQ(l[1].kind, Kind::kWarning);
  EXPECT_EQ(l[1].text, "echo warns");
  EXPECT_EQ(l[2].kind, Kind::kResult);
  EXPECT_EQ(l[2].text, "first");
  EXPECT_EQ(l[3].text, "second");
  EXPECT_FALSE(console_.CanUndo());  // not undoable: not kept
  ASSERT_TRUE(console_.Submit("clear").ok());
  EXPECT_TRUE(console_.lines().empty());
}

TEST_F(ConsoleTest, HelpListsTheConsoleWordsAndTheCommands) {
  ASSERT_TRUE(console_.Submit("help").ok());
  std::string all;
  for (const ConsoleLine& line : console_.lines()) all += line.text + "\n";
  EXPECT_NE(all.find("undo, redo"), std::string::npos) << all;
  EXPECT_NE(all.find("tsTime"), std::string::npos) << all;
}

// The owner's words (the viewer's `masks`) take the rest of the line, show
// their result or their one-line error, are listed by help and are not undone.
TEST_F(ConsoleTest, OwnersWordsRunBeforeTheRegistry) {
  std::vector<std::string> got;
  console_.AddWord("tsShow", "tsShow [on|off]: a display option",
                   [&got](const std::string& args) -> Result<std::string> {
                     got.push_back(args);
                     if (args == "bad") return InvalidArgument("'bad': expected on or off");
                     return "shown " + args;
                   });
  ASSERT_TRUE(console_.Submit("tsShow   on ").ok());
  EXPECT_EQ(Last().kind, Kind::kResult);
  EXPECT_EQ(Last().text, "shown on");
  ASSERT_TRUE(console_.Submit("tsShow").ok());
  const Status bad = console_.Submit("tsShow bad");
  EXPECT_EQ(bad.message(), "tsShow: 'bad': expected on or off");
  EXPECT_EQ(Last().kind, Kind::kError);
  EXPECT_EQ(Last().text, "error: tsShow: 'bad': expected on or off");
  EXPECT_EQ(got, (std::vector<std::string>{"on", "", "bad"}));
  EXPECT_FALSE(console_.CanUndo());
  // A longer word that starts with it is not it: the registry answers.
  EXPECT_FALSE(console_.Submit("tsShowMore").ok());
  EXPECT_EQ(got.size(), 3u);
  ASSERT_TRUE(console_.Submit("help").ok());
  std::string all;
  for (const ConsoleLine& line : console_.lines()) all += line.text + "\n";
  EXPECT_NE(all.find("viewer: tsShow [on|off]: a display option"), std::string::npos) << all;
}

TEST_F(ConsoleTest, HistoryWalksBackAndForth) {
  for (const std::string line : {"tsTime -t 1", "tsEcho", "tsEcho", "tsTime -t 2"})
    ASSERT_TRUE(console_.Submit(line).ok());
  EXPECT_FALSE(console_.Submit("tsFail").ok());  // failed lines are history too
  ASSERT_TRUE(console_.Submit("   ").ok());      // blank: not kept
  ASSERT_EQ(console_.history(),
            (std::vector<std::string>{"tsTime -t 1", "tsEcho", "tsTime -t 2", "tsFail"}));
  EXPECT_EQ(console_.HistoryPrev(), "tsFail");
  EXPECT_EQ(console_.HistoryPrev(), "tsTime -t 2");
  EXPECT_EQ(console_.HistoryPrev(), "tsEcho");
  EXPECT_EQ(console_.HistoryPrev(), "tsTime -t 1");
  EXPECT_EQ(console_.HistoryPrev(), "tsTime -t 1");  // stays at the oldest
  EXPECT_EQ(console_.HistoryNext(), "tsEcho");
  EXPECT_EQ(console_.HistoryNext(), "tsTime -t 2");
  EXPECT_EQ(console_.HistoryNext(), "tsFail");
  EXPECT_EQ(console_.HistoryNext(), "");  // past the newest: an empty line
  ASSERT_TRUE(console_.Submit("tsEcho").ok());
  EXPECT_EQ(console_.HistoryPrev(), "tsEcho");  // Submit restarts from the newest
}

TEST_F(ConsoleTest, ScriptCommandsGoOnTheSameUndoQueue) {
  const std::string path = testing::TempDir("console_script") + "/times.txt";
  std::ofstream(path) << "// two times\ntsTime -t 3\n\ntsTime -t 4  // trailing comment\n";
  ASSERT_TRUE(console_.Submit("tsTime -t 1").ok());
  ASSERT_TRUE(console_.RunScriptFile(path).ok());
  EXPECT_EQ(host_.CurrentTime(), 4);
  ASSERT_TRUE(console_.Undo().ok());
  EXPECT_EQ(host_.CurrentTime(), 3);
  ASSERT_TRUE(console_.Undo().ok());
  EXPECT_EQ(host_.CurrentTime(), 1);
  ASSERT_TRUE(console_.Undo().ok());
  EXPECT_EQ(host_.CurrentTime(), 0);

  const std::string bad = testing::TempDir("console_script") + "/bad.txt";
  std::ofstream(bad) << "tsTime -t 8\ntsFail\ntsTime -t 9\n";
  const Status s = console_.RunScriptFile(bad);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message().rfind(bad + ":2:", 0), 0u) << s.message();
  EXPECT_EQ(host_.CurrentTime(), 8);  // stopped at line 2
  EXPECT_EQ(Last().kind, Kind::kError);
}

TEST(ConsoleWithoutRegistryTest, CommandsAreAnError) {
  ViewerHost host(nullptr);
  Console console(nullptr, host);
  EXPECT_FALSE(console.Submit("kaCurrentTime -t 3").ok());
  EXPECT_EQ(console.lines().back().kind, Kind::kError);
  EXPECT_EQ(host.CurrentTime(), 0);
}

TEST(ViewerHostTest, SwapRigCountsAndMessagesGoToTheSink) {
  ViewerHost host(nullptr);
  EXPECT_EQ(host.rig_version(), 0u);
  host.SwapRig(std::make_unique<Rig>());
  EXPECT_EQ(host.rig_version(), 1u);
  EXPECT_NE(host.GetRig(), nullptr);
  host.SwapRig(nullptr);
  EXPECT_EQ(host.rig_version(), 2u);
  std::vector<std::string> seen;
  host.SetMessageSink([&seen](plugin::MessageLevel, const std::string& t) { seen.push_back(t); });
  host.Message(plugin::MessageLevel::kInfo, "hello");
  EXPECT_EQ(seen, std::vector<std::string>{"hello"});
  EXPECT_TRUE(host.messages().empty());
}

}  // namespace
}  // namespace keyanim::viewer
