// TokenizeCommandLine and ParseArguments (arg_database.h): the one parser
// behind `keyanim exec`, scripts and the viewer console, so every spelling a
// user may type ("-c 4", "--count=4", "-keys 1 5 9") must land in the same
// ArgDatabase, and every mistake must come back naming the command and flag.
#include "keyanim/plugin/api/arg_database.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "keyanim/plugin/api/syntax.h"

namespace keyanim::plugin {
namespace {

using Tokens = std::vector<std::string>;

Tokens Tokenize(const std::string& text) {
  Result<Tokens> tokens = TokenizeCommandLine(text);
  EXPECT_TRUE(tokens.ok()) << text << ": " << tokens.status().message();
  return tokens.ok() ? *tokens : Tokens{};
}

// ---------------------------------------------------------------- tokenizer

TEST(TokenizeCommandLine, SplitsOnAnyWhitespace) {
  EXPECT_EQ(Tokenize("kaLoadRig  a.glb\t-a walk\n"), (Tokens{"kaLoadRig", "a.glb", "-a", "walk"}));
  EXPECT_EQ(Tokenize(""), Tokens{});
  EXPECT_EQ(Tokenize("   \t "), Tokens{});
}

TEST(TokenizeCommandLine, DoubleQuotesGroupAndJoinAdjacentText) {
  EXPECT_EQ(Tokenize(R"(echo "two words" x"y z"w)"), (Tokens{"echo", "two words", "xy zw"}));
  // An empty quoted string is still an argument (an empty name, say).
  EXPECT_EQ(Tokenize(R"(echo "")"), (Tokens{"echo", ""}));
}

TEST(TokenizeCommandLine, BackslashEscapesOnlyQuoteAndBackslashInsideQuotes) {
  EXPECT_EQ(Tokenize(R"(echo "say \"hi\"" "back\\slash" "keep\n")"),
            (Tokens{"echo", "say \"hi\"", "back\\slash", "keep\\n"}));
  // Outside quotes a backslash is ordinary text (Windows-ish paths survive).
  EXPECT_EQ(Tokenize(R"(echo a\b)"), (Tokens{"echo", "a\\b"}));
}

TEST(TokenizeCommandLine, DropsOneTrailingSemicolonButNotAQuotedOne) {
  EXPECT_EQ(Tokenize("kaBake;"), Tokens{"kaBake"});
  EXPECT_EQ(Tokenize("kaBake -c 4 ;"), (Tokens{"kaBake", "-c", "4"}));
  EXPECT_EQ(Tokenize(R"(echo "a";)"), (Tokens{"echo", "a"}));
  EXPECT_EQ(Tokenize(R"(echo "a;")"), (Tokens{"echo", "a;"}));
  EXPECT_EQ(Tokenize("echo a;b"), (Tokens{"echo", "a;b"}));
}

TEST(TokenizeCommandLine, UnterminatedQuoteNamesItsColumn) {
  // The quote is the 6th character (1-based columns, as an editor shows them).
  Result<Tokens> tokens = TokenizeCommandLine(R"(echo "abc)");
  ASSERT_FALSE(tokens.ok());
  EXPECT_EQ(tokens.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(tokens.status().message(), "unterminated quote starting at column 6");
  // A closed quote before it does not count; an escaped quote does not close.
  tokens = TokenizeCommandLine(R"(a "b" "c\")");
  ASSERT_FALSE(tokens.ok());
  EXPECT_EQ(tokens.status().message(), "unterminated quote starting at column 7");
}

// ------------------------------------------------------------------ parser

// Every flag type, a choice flag, multi-use flags and two positionals.
class ParseArgumentsTest : public ::testing::Test {
 protected:
  ParseArgumentsTest() {
    syntax_.SetDescription("test command")
        .AddFlag("c", "count", ArgType::kInt, "how many", "7")
        .AddFlag("s", "scale", ArgType::kDouble, "how big", "1.5")
        .AddFlag("v", "verbose", ArgType::kBool, "talk")
        .AddFlag("k", "keys", ArgType::kIntList, "key frames", "2,4")
        .AddFlag("n", "names", ArgType::kStringList, "joint names");
    syntax_.AddFlag(MakeFlag("m", "mode", ArgType::kString, "", "fast", {"fast", "exact"}));
    FlagSpec tag = MakeFlag("t", "tag", ArgType::kString, "");
    tag.multi_use = true;
    syntax_.AddFlag(tag);
    FlagSpec frame = MakeFlag("f", "frame", ArgType::kInt, "");
    frame.multi_use = true;
    syntax_.AddFlag(frame);
    syntax_.AddArg("model", ArgType::kString, "the model");
    syntax_.AddArg("extra", ArgType::kString, "anything", /*required=*/false);
  }

  Result<ArgDatabase> Parse(const std::string& text) {
    return ParseArguments("keys", syntax_, Tokenize(text));
  }
  ArgDatabase ParseOk(const std::string& text) {
    Result<ArgDatabase> db = Parse(text);
    EXPECT_TRUE(db.ok()) << text << ": " << db.status().message();
    return db.ok() ? *db : ArgDatabase();
  }
  // The error message of text that must not parse ("" if it parsed).
  std::string Error(const std::string& text) {
    Result<ArgDatabase> db = Parse(text);
    if (db.ok()) return "";
    EXPECT_EQ(db.status().code(), StatusCode::kInvalidArgument) << text;
    return db.status().message();
  }

  Syntax syntax_;
};

TEST_F(ParseArgumentsTest, EverySpellingOfAFlagIsTheSameFlag) {
  for (const char* text : {"m.json -c 4", "m.json -count 4", "m.json --count 4", "m.json --count=4",
                           "m.json -c=4", "-c 4 m.json"}) {
    const ArgDatabase db = ParseOk(text);
    EXPECT_TRUE(db.IsFlagSet("count")) << text;
    EXPECT_EQ(db.FlagUses("count"), 1) << text;
    EXPECT_EQ(db.GetInt("count"), 4) << text;
    ASSERT_EQ(db.NumArgs(), 1) << text;
    EXPECT_EQ(db.Arg(0), "m.json") << text;
  }
}

TEST_F(ParseArgumentsTest, NegativeNumbersAreValuesNotFlags) {
  const ArgDatabase db = ParseOk("m -c -3 -s -.5");
  EXPECT_EQ(db.GetInt("count"), -3);
  EXPECT_EQ(db.GetDouble("scale"), -0.5);
}

TEST_F(ParseArgumentsTest, BoolFlagsTakeNoValue) {
  ArgDatabase db = ParseOk("-v m.json");
  EXPECT_TRUE(db.GetBool("verbose"));
  ASSERT_EQ(db.NumArgs(), 1);  // m.json was not eaten as the flag's value
  EXPECT_EQ(db.Arg(0), "m.json");

  db = ParseOk("m.json");
  EXPECT_FALSE(db.IsFlagSet("verbose"));
  EXPECT_FALSE(db.GetBool("verbose"));

  // An explicit --flag=VALUE is set, with that truth value.
  for (const char* off : {"--verbose=0", "--verbose=off", "--verbose=false", "--verbose=no"}) {
    db = ParseOk(std::string("m ") + off);
    EXPECT_TRUE(db.IsFlagSet("verbose")) << off;
    EXPECT_FALSE(db.GetBool("verbose")) << off;
  }
  EXPECT_TRUE(ParseOk("m --verbose=yes").GetBool("verbose"));
}

TEST_F(ParseArgumentsTest, IntListsFromOneValueOrFollowingIntegers) {
  EXPECT_EQ(ParseOk("m -k 1,5,9").GetIntList("keys"), (std::vector<int>{1, 5, 9}));
  EXPECT_EQ(ParseOk("m --keys=1,5,9").GetIntList("keys"), (std::vector<int>{1, 5, 9}));

  // "-keys 1 5 9" takes every following integer token, and stops at the first
  // one that is not an integer (here the positional).
  ArgDatabase db = ParseOk("-keys 1 5 9 m.json");
  EXPECT_EQ(db.GetIntList("keys"), (std::vector<int>{1, 5, 9}));
  ASSERT_EQ(db.NumArgs(), 1);
  EXPECT_EQ(db.Arg(0), "m.json");
  EXPECT_EQ(ParseOk("m -k -3 4").GetIntList("keys"), (std::vector<int>{-3, 4}));

  // An inline value is the whole list: the next integer is a positional.
  db = ParseOk("m --keys=1 9");
  EXPECT_EQ(db.GetIntList("keys"), std::vector<int>{1});
  ASSERT_EQ(db.NumArgs(), 2);
  EXPECT_EQ(db.Arg(1), "9");
}

TEST_F(ParseArgumentsTest, StringListsSplitOnCommas) {
  ArgDatabase db = ParseOk("m -n exact,own x");
  EXPECT_EQ(db.GetStringList("names"), (std::vector<std::string>{"exact", "own"}));
  // A string list takes one value: "x" is the optional positional.
  ASSERT_EQ(db.NumArgs(), 2);
  EXPECT_EQ(db.Arg(1), "x");
}

TEST_F(ParseArgumentsTest, MultiUseFlagsKeepEveryUseInOrder) {
  const ArgDatabase db = ParseOk("m -t b -tag a --tag=c -f 3 -frame 1 -f 2");
  ASSERT_EQ(db.FlagUses("tag"), 3);
  EXPECT_EQ(db.GetString("tag", 0), "b");
  EXPECT_EQ(db.GetString("tag", 1), "a");
  EXPECT_EQ(db.GetString("tag", 2), "c");
  ASSERT_EQ(db.FlagUses("frame"), 3);
  EXPECT_EQ(db.GetInt("frame", 0), 3);
  EXPECT_EQ(db.GetInt("frame", 1), 1);
  EXPECT_EQ(db.GetInt("frame", 2), 2);
  // A use past the last is absent: the (empty) default.
  EXPECT_EQ(db.GetString("tag", 3), "");
}

TEST_F(ParseArgumentsTest, ASingleUseFlagGivenTwiceIsAnError) {
  EXPECT_EQ(Error("m -c 1 -count 2"), "keys: -count given more than once");
}

TEST_F(ParseArgumentsTest, UnsetFlagsReturnTheirDefaults) {
  const ArgDatabase db = ParseOk("m");
  for (const char* name : {"count", "scale", "verbose", "keys", "names", "mode", "tag"}) {
    EXPECT_FALSE(db.IsFlagSet(name)) << name;
    EXPECT_EQ(db.FlagUses(name), 0) << name;
  }
  EXPECT_EQ(db.GetInt("count"), 7);
  EXPECT_EQ(db.GetDouble("scale"), 1.5);
  EXPECT_EQ(db.GetIntList("keys"), (std::vector<int>{2, 4}));
  EXPECT_EQ(db.GetString("mode"), "fast");
  EXPECT_EQ(db.GetStringList("names"), std::vector<std::string>{});
  EXPECT_EQ(db.GetString("tag"), "");
  EXPECT_FALSE(db.GetBool("verbose"));
  EXPECT_EQ(db.GetInt("no_such_flag"), 0);
  EXPECT_EQ(db.NumArgs(), 1);  // the optional positional is simply absent
}

// The database copies the defaults: it outlives the Syntax it was parsed with.
TEST(ParseArguments, DefaultsOutliveATemporarySyntax) {
  auto make = [] {
    Syntax s;
    s.AddFlag("c", "count", ArgType::kInt, "how many", "7");
    return s;
  };
  const Result<ArgDatabase> db = ParseArguments("x", make(), {});
  ASSERT_TRUE(db.ok()) << db.status().message();
  EXPECT_FALSE(db->IsFlagSet("count"));
  EXPECT_EQ(db->GetInt("count"), 7);
}

TEST_F(ParseArgumentsTest, DoubleDashEndsTheFlags) {
  const ArgDatabase db = ParseOk("-- -c");
  EXPECT_FALSE(db.IsFlagSet("count"));
  ASSERT_EQ(db.NumArgs(), 1);
  EXPECT_EQ(db.Arg(0), "-c");
}

TEST_F(ParseArgumentsTest, ErrorsNameTheCommandAndTheFlag) {
  EXPECT_EQ(Error("m -c four"), "keys: -count expects an integer, got 'four'");
  EXPECT_EQ(Error("m -c 99999999999"), "keys: -count expects an integer, got '99999999999'");
  EXPECT_EQ(Error("m -s abc"), "keys: -scale expects a number, got 'abc'");
  EXPECT_EQ(Error("m -s inf"), "keys: -scale expects a number, got 'inf'");
  EXPECT_EQ(Error("m -k 1,x,3"), "keys: -keys expects a list of integers, got 'x'");
  EXPECT_EQ(Error("m -zzz"), "keys: unknown flag '-zzz'");
  EXPECT_EQ(Error("m --zzz=1"), "keys: unknown flag '--zzz=1'");
  EXPECT_EQ(Error("m -c"), "keys: -count expects an integer, got nothing");
  EXPECT_EQ(Error("m -c -v"), "keys: -count expects an integer, got nothing");
  EXPECT_EQ(Error("m -mode slow"), "keys: -mode must be one of fast|exact, got 'slow'");
  EXPECT_EQ(Error(""), "keys: missing argument model");
  EXPECT_EQ(Error("m e x"), "keys: unexpected argument 'x'");
}

TEST_F(ParseArgumentsTest, ChoicesAcceptEveryListedValue) {
  EXPECT_EQ(ParseOk("m -m exact").GetString("mode"), "exact");
  EXPECT_EQ(ParseOk("m -m fast").GetString("mode"), "fast");
}

TEST(ParseArguments, MissingRequiredFlagNamesIt) {
  Syntax syntax;
  FlagSpec out = MakeFlag("o", "out", ArgType::kString, "");
  out.required = true;
  syntax.AddFlag(out);
  Result<ArgDatabase> db = ParseArguments("kaExport", syntax, {"-v"});
  ASSERT_FALSE(db.ok());
  EXPECT_EQ(db.status().message(), "kaExport: unknown flag '-v'");
  db = ParseArguments("kaExport", syntax, {});
  ASSERT_FALSE(db.ok());
  EXPECT_EQ(db.status().message(), "kaExport: missing required flag -out");
  db = ParseArguments("kaExport", syntax, {"-o", "a.glb"});
  ASSERT_TRUE(db.ok()) << db.status().message();
  EXPECT_EQ(db->GetString("out"), "a.glb");
}

TEST(ParseArguments, AListPositionalTakesEveryRemainingToken) {
  Syntax syntax;
  syntax.AddArg("name", ArgType::kString, "a name").AddArg("frames", ArgType::kIntList, "frames");
  Result<ArgDatabase> db = ParseArguments("pick", syntax, {"a", "3", "4,5", "6"});
  ASSERT_TRUE(db.ok()) << db.status().message();
  ASSERT_EQ(db->NumArgs(), 2);
  EXPECT_EQ(db->Arg(0), "a");
  EXPECT_EQ(db->Arg(1), "3,4,5,6");  // normalised to one comma-joined value
  EXPECT_EQ(db->ArgIntList(1), (std::vector<int>{3, 4, 5, 6}));
  db = ParseArguments("pick", syntax, {"a", "3", "x"});
  ASSERT_FALSE(db.ok());
  EXPECT_EQ(db.status().message(), "pick: frames expects a list of integers, got 'x'");
}

}  // namespace
}  // namespace keyanim::plugin
