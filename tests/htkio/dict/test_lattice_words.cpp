// A word network read against a dictionary: the first missing word in the
// order HTK reads the file.
#include <gtest/gtest.h>

#include "htkio/base/error.h"
#include "htkio/dict/lattice_words.h"

using namespace ghtk;

TEST(LatticeWords, FirstWordMissingAsHtkReadsTheFile) {
  // The sub-lattice is defined (and read) before the main network.
  Lattice lat = parse_slf(
      "SUBLAT=g\nN=2 L=1\nI=0 W=inner\nI=1 W=!NULL\nJ=0 S=0 E=1\n.\n"
      "N=3 L=2\nI=0 W=zed\nI=1 L=g\nI=2 W=abc\nJ=0 S=0 E=1\nJ=1 S=1 E=2\n",
      "t.slf");
  auto first_missing = [&](const char* dict) {
    try {
      require_words_in_dict(lat, Dictionary::parse(dict, "d"));
      return std::string("none");
    } catch (const HtkError& e) {
      EXPECT_EQ(e.code(), 8251);
      return std::string(e.what());
    }
  };
  EXPECT_EQ(first_missing("x x\n"), "ReadLattice: Word inner not in dict");
  EXPECT_EQ(first_missing("inner i\n"), "ReadLattice: Word zed not in dict");
  EXPECT_EQ(first_missing("inner i\nzed z\n"), "ReadLattice: Word abc not in dict");
  EXPECT_EQ(first_missing("inner i\nzed z\nabc a\n"), "none");
}
