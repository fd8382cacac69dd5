#include "cli.hpp"

#include <gtest/gtest.h>

namespace df::app {
namespace {

TEST(CliParse, RunWithOptions) {
  const Invocation inv = parse({"run", "c.yaml", "--out", "d", "--threads", "2", "--set", "dp=0.1", "--set",
                                "time.end=1", "--force", "--catalyst", "p.py", "--quiet"});
  EXPECT_EQ(inv.command, Command::Run);
  EXPECT_EQ(inv.run.case_file, "c.yaml");
  EXPECT_EQ(*inv.run.out_dir, "d");
  EXPECT_EQ(inv.run.threads, 2);
  EXPECT_EQ(inv.run.overrides, (std::vector<std::string>{"dp=0.1", "time.end=1"}));
  EXPECT_EQ(inv.run.catalyst_scripts, (std::vector<std::string>{"p.py"}));
  EXPECT_TRUE(inv.run.force);
  EXPECT_TRUE(inv.run.quiet);
}

TEST(CliParse, HelpAndVersion) {
  EXPECT_EQ(parse({"--help"}).command, Command::Help);
  EXPECT_EQ(parse({"--version"}).command, Command::Version);
  EXPECT_EQ(parse({"run", "--help"}).command, Command::Help);
  EXPECT_NE(help_text().find("--threads"), std::string::npos);
}

TEST(CliParse, Errors) {
  EXPECT_THROW(parse({}), UsageError);
  EXPECT_THROW(parse({"fly"}), UsageError);
  EXPECT_THROW(parse({"run"}), UsageError);
  EXPECT_THROW(parse({"run", "a.yaml", "b.yaml"}), UsageError);
  EXPECT_THROW(parse({"run", "a.yaml", "--threads", "0"}), UsageError);
  EXPECT_THROW(parse({"run", "a.yaml", "--threads", "2x"}), UsageError);
  EXPECT_THROW(parse({"run", "a.yaml", "--set", "novalue"}), UsageError);
  EXPECT_THROW(parse({"run", "a.yaml", "--out"}), UsageError);
  EXPECT_THROW(parse({"run", "a.yaml", "--bogus"}), UsageError);
}

TEST(CliParse, MaxMemorySizes) {
  EXPECT_EQ(*parse({"run", "a.yaml", "--max-memory", "8G"}).run.max_memory, 8.0 * 1024 * 1024 * 1024);
  EXPECT_EQ(parse_size("512M"), 512.0 * 1024 * 1024);
  EXPECT_EQ(parse_size("1.5GiB"), 1.5 * 1024 * 1024 * 1024);
  EXPECT_EQ(parse_size("2GB"), 2.0 * 1024 * 1024 * 1024);
  EXPECT_EQ(parse_size("300000"), 300000.0);
  EXPECT_EQ(parse_size("64k"), 65536.0);
  EXPECT_EQ(*parse({"run", "--restart", "runs/x", "--max-memory", "1T"}).run.max_memory, 1024.0 * 1024 * 1024 * 1024);
  for (const char* bad : {"", "G", "-1G", "0", "8X", "8GiBs", "nan", "inf"})
    EXPECT_THROW(parse_size(bad), UsageError) << bad;
  EXPECT_THROW(parse({"run", "a.yaml", "--max-memory"}), UsageError);
}

}  // namespace
}  // namespace df::app
