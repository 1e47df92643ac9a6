// HBuild against HTK 3.4.1 (outputs inlined below). HTK orders the words
// of a loop by its hash table, which depends on memory addresses; the
// inlined run had them in word-list order, the order we always use.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <sstream>

#include "htkio/base/files.h"
#include "lattice/wordnet/net_queries.h"
#include "lattice/wordnet/word_loop.h"
#include "tests/support/testing.h"

using namespace ghtk;
namespace t = ghtk::test;

namespace {

const char* kWords = "PoS\nPoH\nREL\nSIL\nGARB\nTip\n";

// A two-level lattice: SIL, the sub-lattice "grasp" (PoS | PoH), REL, SIL.
const char* const kMultiLevel = R"TXT(VERSION=1.0
SUBLAT=grasp
N=4 L=4
I=0 W=!NULL
I=1 W=PoS
I=2 W=PoH
I=3 W=!NULL
J=0 S=0 E=1
J=1 S=0 E=2
J=2 S=1 E=3
J=3 S=2 E=3
.
N=4 L=3
I=0 W=SIL
I=1 L=grasp
I=2 W=REL
I=3 W=SIL
J=0 S=0 E=1 l=-1.0
J=1 S=1 E=2
J=2 S=2 E=3
)TXT";

TEST(HBuildTool, ExpandsMultiLevelLatticeAsHTK) {
  t::TempDir tmp;
  t::spit(tmp / "wl", kWords);
  t::spit(tmp / "ml.slf", kMultiLevel);
  auto r = t::run(t::tool("HBuild") + " -x " + tmp / "ml.slf " + tmp / "wl " + tmp / "o.slf");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(t::slurp(tmp / "o.slf"), R"TXT(VERSION=1.0
N=7    L=7    
I=0    W=SIL                 
I=1    W=REL                 
I=2    W=SIL                 
I=3    W=!NULL               
I=4    W=PoS                 
I=5    W=PoH                 
I=6    W=!NULL               
J=0     S=6    E=1    l=0.00     
J=1     S=1    E=2    l=0.00     
J=2     S=0    E=3    l=-1.00    
J=3     S=3    E=4    l=0.00     
J=4     S=3    E=5    l=0.00     
J=5     S=4    E=6    l=0.00     
J=6     S=5    E=6    l=0.00     
)TXT");
}

// A word loop's arcs as (start, end, likelihood) with each word node named
// by its word (the four !NULL nodes by their number, which HTK fixes), sorted:
// equal for two loops that differ only in the numbering of their words.
std::vector<std::string> loop_arcs(const std::string& slf) {
  static const std::regex node(R"(^I=(\d+)\s+W=(\S+))"), arc(R"(^J=\d+\s+S=(\d+)\s+E=(\d+)\s+l=(\S+))");
  std::vector<std::string> names, arcs;
  std::istringstream in(slf);
  std::smatch m;
  for (std::string line; std::getline(in, line);) {
    if (std::regex_search(line, m, node)) {
      names.push_back(m[2] == "!NULL" ? "!NULL#" + m[1].str() : m[2].str());
    } else if (std::regex_search(line, m, arc)) {
      arcs.push_back(names.at(std::stoul(m[1])) + " " + names.at(std::stoul(m[2])) + " " + m[3].str());
    }
  }
  std::sort(arcs.begin(), arcs.end());
  return arcs;
}

TEST(HBuildTool, HundredWordLoopIsHtksUpToWordOrder) {
  t::TempDir tmp;
  auto r = t::run(t::tool("HBuild") + " " + t::source("tests/golden/hbuild/words100") + " " + tmp / "loop.slf");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string ours = t::slurp(tmp / "loop.slf"), htk = t::slurp(t::source("tests/golden/hbuild/loop100.slf"));
  EXPECT_EQ(ours.substr(0, ours.find("I=")), htk.substr(0, htk.find("I=")));  // version, sizes
  const auto arcs = loop_arcs(ours);
  EXPECT_EQ(arcs.size(), 203u);
  EXPECT_EQ(arcs, loop_arcs(htk));
}

TEST(HBuildTool, Errors) {
  t::TempDir tmp;
  t::spit(tmp / "wl", "PoS\n");
  t::spit(tmp / "ml.slf", kMultiLevel);
  auto r = t::run(t::tool("HBuild") + " -x " + tmp / "ml.slf " + tmp / "wl " + tmp / "o.slf");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("not in dict"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(tmp / "o.slf"));
  r = t::run(t::tool("HBuild") + " -w lm -n lm " + tmp / "wl " + tmp / "o.slf");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("Can only specifiy one of -m, -n, -w, -x"), std::string::npos) << r.err;
  r = t::run(t::tool("HBuild") + " -w " + tmp / "nowp " + tmp / "wl " + tmp / "o.slf");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find(tmp / "nowp"), std::string::npos) << r.err;
  r = t::run(t::tool("HBuild") + " " + tmp / "missing " + tmp / "o.slf");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(tmp / "o.slf"));
  r = t::run(t::tool("HBuild") + " " + tmp / "wl");
  EXPECT_NE(r.status, 0);
}

}  // namespace
