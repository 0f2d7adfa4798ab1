// `cardio4d bench` refuses a data set it was asked for and cannot find, instead of dropping its
// rows from the tables without a word.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "support/TempDir.h"

namespace {

using cardio::TempDir;

TEST(CliBench, NamedHeadCtThatIsMissingExitsTwoNamingIt) {
  TempDir dir;
  const std::string missing = dir.file("no-such-head.mhd"), err = dir.file("stderr.txt");
  const std::string command = std::string("'") + CARDIO4D_BINARY + "' bench --head '" + missing +
                              "' > /dev/null 2> '" + err + "'";
  const int raw = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 2) << text.str();
  EXPECT_NE(text.str().find(missing + ": no such file"), std::string::npos) << text.str();
}

}  // namespace
