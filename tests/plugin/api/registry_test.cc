// Registry, Execute and UndoStack (registry.h) with commands defined here, so
// that the contract is tested apart from any real plugin: registration and
// ownership, longest-name dispatch, the built-in help, and undo/redo that
// restores the host exactly.
#include "keyanim/plugin/api/registry.h"

#include <gtest/gtest.h>

#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "keyanim/plugin/api/host.h"
#include "move_time_command.h"

namespace keyanim::plugin {
namespace {

// stepTime [-b/-by F]: adds F (default 1) to the scene time. Undo restores
// the time it saw, not time - F, so that undo is exact in floating point.
class StepTimeCommand : public testing::MoveTimeCommand {
 public:
  static Syntax MakeSyntax() {
    Syntax s;
    s.SetDescription("advance the scene time")
        .AddFlag("b", "by", ArgType::kDouble, "how many frames", "1");
    return s;
  }
  Status DoIt(const ArgDatabase& args, Host& host) override {
    return MoveTo(host, host.CurrentTime() + args.GetDouble("by"));
  }
};

// echo WORDS...: returns its words; changes nothing, so it is not undoable.
class EchoCommand : public Command {
 public:
  static Syntax MakeSyntax() {
    Syntax s;
    s.SetDescription("print the words").AddArg("words", ArgType::kStringList, "text", false);
    return s;
  }
  Status DoIt(const ArgDatabase& args, Host&) override {
    std::string text;
    for (const std::string& w : args.ArgStringList(0)) text += (text.empty() ? "" : " ") + w;
    SetResult(text);
    return Status::Ok();
  }
};

// Returns its registered name and its words, to show which entry Execute chose.
template <const char* kName>
class NamedCommand : public Command {
 public:
  static Syntax MakeSyntax() {
    Syntax s;
    s.AddArg("words", ArgType::kStringList, "text", false);
    return s;
  }
  Status DoIt(const ArgDatabase& args, Host&) override {
    std::string text = kName;
    if (args.NumArgs() > 0) {
      for (const std::string& w : args.ArgStringList(0)) text += " [" + w + "]";
    }
    SetResult(text);
    return Status::Ok();
  }
};
constexpr char kGrp[] = "grp";
constexpr char kGrpSub[] = "grp sub";
constexpr char kGrpSubDeep[] = "grp sub deep";

class FailingCommand : public Command {
 public:
  Status DoIt(const ArgDatabase&, Host&) override { return DataLoss("it failed"); }
};

// Commands that throw: the registry turns each into the command's one-line error.
class ThrowingCommand : public Command {
 public:
  Status DoIt(const ArgDatabase&, Host&) override { throw std::runtime_error("boom"); }
};
class OutOfMemoryCommand : public Command {
 public:
  Status DoIt(const ArgDatabase&, Host&) override { throw std::bad_alloc(); }
};

// Undoable, but its UndoIt fails: the stack must then stay as it was.
class StuckCommand : public Command {
 public:
  Status DoIt(const ArgDatabase&, Host&) override { return Status::Ok(); }
  Status UndoIt(Host&) override { return Internal("cannot undo"); }
  bool IsUndoable() const override { return true; }
};

CommandEntry Entry(const std::string& name, CommandCreator create, SyntaxCreator syntax = nullptr,
                   const std::string& owner = "") {
  CommandEntry e;
  e.name = name;
  e.create = create;
  e.syntax = syntax;
  e.owner = owner;
  return e;
}

class RegistryTest : public ::testing::Test {
 protected:
  RegistryTest() : host_(&registry_) {
    for (CommandEntry e :
         {Entry("stepTime", &CreateCommand<StepTimeCommand>, &StepTimeCommand::MakeSyntax),
          Entry("echo", &CreateCommand<EchoCommand>, &EchoCommand::MakeSyntax),
          Entry("grp", &CreateCommand<NamedCommand<kGrp>>, &NamedCommand<kGrp>::MakeSyntax),
          Entry("grp sub", &CreateCommand<NamedCommand<kGrpSub>>,
                &NamedCommand<kGrpSub>::MakeSyntax),
          Entry("grp sub deep", &CreateCommand<NamedCommand<kGrpSubDeep>>,
                &NamedCommand<kGrpSubDeep>::MakeSyntax),
          Entry("fail", &CreateCommand<FailingCommand>),
          Entry("throws", &CreateCommand<ThrowingCommand>),
          Entry("oom", &CreateCommand<OutOfMemoryCommand>),
          Entry("stuck", &CreateCommand<StuckCommand>)}) {
      Status s = registry_.RegisterCommand(e);
      EXPECT_TRUE(s.ok()) << s.message();
    }
  }

  // The result of a command line that must succeed; an undoable one is pushed.
  std::string Run(const std::string& line) {
    Result<std::unique_ptr<Command>> command = Execute(registry_, host_, line);
    EXPECT_TRUE(command.ok()) << line << ": " << command.status().message();
    if (!command.ok()) return "ERROR";
    std::string result = (*command)->result();
    undo_.Push(std::move(*command));
    return result;
  }
  std::string Error(const std::string& line) {
    Result<std::unique_ptr<Command>> command = Execute(registry_, host_, line);
    return command.ok() ? std::string() : command.status().message();
  }

  Registry registry_;
  SceneHost host_;
  UndoStack undo_;
};

TEST_F(RegistryTest, RegistrationErrors) {
  Status s = registry_.RegisterCommand(Entry("echo", &CreateCommand<EchoCommand>));
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(), "command 'echo' is already registered");
  s = registry_.RegisterCommand(Entry("", &CreateCommand<EchoCommand>));
  EXPECT_EQ(s.message(), "cannot register a command without a name");
  s = registry_.RegisterCommand(Entry("nothing", nullptr));
  EXPECT_EQ(s.message(), "command 'nothing': no creator function");
  EXPECT_EQ(registry_.FindCommand("nothing"), nullptr);
  // The original entry survived the duplicate attempt.
  EXPECT_TRUE(registry_.FindCommand("echo")->syntax == &EchoCommand::MakeSyntax);
  EXPECT_EQ(registry_.DeregisterCommand("nothing").code(), StatusCode::kNotFound);
  EXPECT_EQ(registry_.CommandNames(),
            (std::vector<std::string>{"echo", "fail", "grp", "grp sub", "grp sub deep", "oom",
                                      "stepTime", "stuck", "throws"}));
}

TEST_F(RegistryTest, DuplicateErrorNamesTheOwner) {
  ASSERT_TRUE(
      registry_.RegisterCommand(Entry("owned", &CreateCommand<EchoCommand>, nullptr, "libA.so"))
          .ok());
  EXPECT_EQ(registry_.RegisterCommand(Entry("owned", &CreateCommand<EchoCommand>)).message(),
            "command 'owned' is already registered by libA.so");
}

TEST_F(RegistryTest, ExecuteMatchesTheLongestRegisteredName) {
  EXPECT_EQ(Run("grp sub arg"), "grp sub [arg]");
  EXPECT_EQ(Run("grp other arg"), "grp [other] [arg]");
  EXPECT_EQ(Run("grp sub deep x y"), "grp sub deep [x] [y]");
  EXPECT_EQ(Run("grp"), "grp");
  EXPECT_EQ(Run("echo \"two words\" three;"), "two words three");
}

TEST_F(RegistryTest, ExecuteErrorsArePrefixedWithTheCommand) {
  EXPECT_EQ(Error("nope 1 2"), "unknown command 'nope' (help lists the commands)");
  EXPECT_EQ(Error(""), "empty command line");
  EXPECT_EQ(Error("echo \"open"), "unterminated quote starting at column 6");
  EXPECT_EQ(Error("fail"), "fail: it failed");
  EXPECT_EQ(Error("stepTime -by x"), "stepTime: -by expects a number, got 'x'");
  EXPECT_EQ(host_.CurrentTime(), 0.0);  // the failed parse ran nothing
}

TEST_F(RegistryTest, ExecuteWithParsedArgumentsUsesTheCommandsDefaults) {
  // No syntax attached to this database: Execute supplies the entry's, so the
  // unset -by flag reads its default 1.
  ArgDatabase none;
  ASSERT_TRUE(Execute(registry_, host_, "stepTime", none).ok());
  EXPECT_EQ(host_.CurrentTime(), 1.0);
  ArgDatabase by;
  by.SetFlag("by", "2.5");
  ASSERT_TRUE(Execute(registry_, host_, "stepTime", by).ok());
  EXPECT_EQ(host_.CurrentTime(), 3.5);
  EXPECT_EQ(Execute(registry_, host_, "nope", none).status().code(), StatusCode::kNotFound);
}

TEST_F(RegistryTest, HelpListsCommandsAndHelpNameShowsTheUsage) {
  const std::string all = Run("help");
  for (const char* text :
       {"stepTime", "advance the scene time", "echo", "print the words", "grp sub deep", "help"}) {
    EXPECT_NE(all.find(text), std::string::npos) << text << " in\n" << all;
  }
  EXPECT_EQ(Run("help stepTime"),
            "stepTime [-b|-by FLOAT]\n"
            "  advance the scene time\n"
            "  -b|-by FLOAT: how many frames [default 1]\n");
  EXPECT_EQ(Run("help grp sub"), "grp sub [words...]\n  words: text\n");
  EXPECT_EQ(Error("help nope"), "help: unknown command 'nope'");
  EXPECT_FALSE(undo_.CanUndo());  // help is not a scene change
}

TEST_F(RegistryTest, UndoAndRedoRestoreTheHostExactly) {
  Run("stepTime -by 0.1");
  Run("stepTime -by 0.2");
  ASSERT_EQ(host_.CurrentTime(), 0.1 + 0.2);
  ASSERT_TRUE(undo_.Undo(host_).ok());
  EXPECT_EQ(host_.CurrentTime(), 0.1);  // exact, not (0.1 + 0.2) - 0.2
  ASSERT_TRUE(undo_.Undo(host_).ok());
  EXPECT_EQ(host_.CurrentTime(), 0.0);
  EXPECT_FALSE(undo_.CanUndo());
  ASSERT_TRUE(undo_.CanRedo());
  ASSERT_TRUE(undo_.Redo(host_).ok());
  EXPECT_EQ(host_.CurrentTime(), 0.1);
  ASSERT_TRUE(undo_.Redo(host_).ok());
  EXPECT_EQ(host_.CurrentTime(), 0.1 + 0.2);
  EXPECT_FALSE(undo_.CanRedo());
  Status s = undo_.Redo(host_);
  EXPECT_EQ(s.code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(s.message(), "nothing to redo");
}

TEST_F(RegistryTest, UndoOnAnEmptyStackIsAnError) {
  Status s = undo_.Undo(host_);
  EXPECT_EQ(s.code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(s.message(), "nothing to undo");
  undo_.Push(nullptr);  // ignored
  EXPECT_FALSE(undo_.CanUndo());
}

TEST_F(RegistryTest, NonUndoableCommandsAreNotPushed) {
  Run("echo hello");
  EXPECT_FALSE(undo_.CanUndo());
  Run("stepTime -by 4");
  Run("echo again");
  ASSERT_TRUE(undo_.Undo(host_).ok());  // undoes stepTime, the echo was never kept
  EXPECT_EQ(host_.CurrentTime(), 0.0);
  EXPECT_FALSE(undo_.CanUndo());
}

TEST_F(RegistryTest, ANewPushClearsTheRedoSide) {
  Run("stepTime -by 1");
  Run("stepTime -by 2");
  ASSERT_TRUE(undo_.Undo(host_).ok());
  ASSERT_TRUE(undo_.CanRedo());
  Run("stepTime -by 10");
  EXPECT_EQ(host_.CurrentTime(), 11.0);
  EXPECT_FALSE(undo_.CanRedo());
  EXPECT_FALSE(undo_.Redo(host_).ok());
  ASSERT_TRUE(undo_.Undo(host_).ok());
  EXPECT_EQ(host_.CurrentTime(), 1.0);
  undo_.Clear();
  EXPECT_FALSE(undo_.CanUndo());
  EXPECT_FALSE(undo_.CanRedo());
}

TEST_F(RegistryTest, ACommandsExceptionIsItsOneLineError) {
  EXPECT_EQ(Error("throws"), "throws: boom");
  EXPECT_EQ(Error("oom"), "oom: out of memory");
  EXPECT_EQ(Run("echo still"), "still");  // the registry keeps working after either
}

TEST_F(RegistryTest, AFailedUndoLeavesTheStackUnchanged) {
  Run("stepTime -by 3");
  Run("stuck");
  Status s = undo_.Undo(host_);
  EXPECT_EQ(s.message(), "cannot undo");
  EXPECT_TRUE(undo_.CanUndo());
  EXPECT_FALSE(undo_.CanRedo());
  EXPECT_EQ(host_.CurrentTime(), 3.0);
}

TEST(Registry, DeregisterOwnerRemovesOnlyThatOwnersEntries) {
  Registry registry;
  // Entries without an owner take the current one (what the loader sets).
  registry.SetCurrentOwner("libA.so");
  ASSERT_TRUE(registry.RegisterCommand(Entry("a1", &CreateCommand<EchoCommand>)).ok());
  ASSERT_TRUE(registry.RegisterCommand(Entry("a2", &CreateCommand<EchoCommand>)).ok());
  ASSERT_TRUE(
      registry.RegisterCommand(Entry("b2", &CreateCommand<EchoCommand>, nullptr, "libB.so")).ok());
  registry.SetCurrentOwner("libB.so");
  ASSERT_TRUE(registry.RegisterCommand(Entry("b1", &CreateCommand<EchoCommand>)).ok());
  registry.SetCurrentOwner("");
  ASSERT_TRUE(registry.RegisterCommand(Entry("host", &CreateCommand<EchoCommand>)).ok());
  EXPECT_EQ(registry.FindCommand("a1")->owner, "libA.so");
  EXPECT_EQ(registry.FindCommand("b2")->owner, "libB.so");  // an explicit owner wins
  EXPECT_EQ(registry.FindCommand("host")->owner, "");

  registry.DeregisterOwner("libA.so");
  EXPECT_EQ(registry.CommandNames(), (std::vector<std::string>{"b1", "b2", "host"}));
  registry.DeregisterOwner("libB.so");
  EXPECT_EQ(registry.CommandNames(), std::vector<std::string>{"host"});
}

}  // namespace
}  // namespace keyanim::plugin
