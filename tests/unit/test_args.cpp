#include <gtest/gtest.h>

#include "common/util/args.hpp"

using taut::util::ArgError;
using taut::util::Args;

namespace {
Args make() {
  Args a;
  a.option("domain", "N", "domain", "0").flag("json", "json").positional("TOPIC", "topic");
  return a;
}
std::string error_of(const std::vector<std::string>& argv) {
  Args a = make();
  try {
    a.parse(argv);
  } catch (const ArgError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(Args, ParsesValuesFlagsAndPositionals) {
  Args a = make();
  a.parse(std::vector<std::string>{"taut/health", "--domain=7", "--json"});
  EXPECT_EQ(a.get_int("domain"), 7);
  EXPECT_TRUE(a.has("json"));
  EXPECT_EQ(a.positionals().at(0), "taut/health");
  Args b = make();
  b.parse(std::vector<std::string>{"--domain", "9", "t"});
  EXPECT_EQ(b.get("domain"), "9");
  EXPECT_FALSE(b.has("json"));
}

TEST(Args, ErrorsAreSpecific) {
  EXPECT_EQ(error_of({"t", "--domian", "3"}), "unknown option --domian (did you mean --domain?)");
  EXPECT_EQ(error_of({"t", "--domain"}), "option --domain needs a value (N)");
  EXPECT_EQ(error_of({"t", "--json=1"}), "option --json takes no value");
  EXPECT_EQ(error_of({}), "missing argument TOPIC");
  EXPECT_EQ(error_of({"a", "b"}), "unexpected argument 'b'");
  Args a = make();
  a.parse(std::vector<std::string>{"t", "--domain", "x"});
  EXPECT_THROW(a.get_int("domain"), ArgError);
}

#include "common/util/text.hpp"

// A help text that names its default is not followed by a second one.
TEST(Args, HelpShowsOneDefault) {
  Args a;
  a.option("from", "X", "start (default: the scenario's)", "0")
      .option("speed", "V", "speed", "1.5");
  const std::string h = a.help();
  EXPECT_NE(h.find("start (default: the scenario's)\n"), std::string::npos) << h;
  EXPECT_NE(h.find("speed (default 1.5)"), std::string::npos) << h;
}

TEST(Text, SplitAndClosest) {
  EXPECT_EQ(taut::util::split("a,b,,c", ','), (std::vector<std::string>{"a", "b", "", "c"}));
  EXPECT_TRUE(taut::util::split("", ',').empty());
  EXPECT_EQ(taut::util::closest("rate", {"rate_hz", "beams"}), "rate_hz");
  EXPECT_EQ(taut::util::closest("xyzzy", {"rate_hz", "beams"}), "");
}
