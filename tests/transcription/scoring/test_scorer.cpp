// The scorer (HResults' engine) in process: counts worked out by hand for
// tiny reference/recognition pairs, printed in HTK's layout (the figures
// HTK 3.4.1 prints for the same counts: %Corr = H/N, Acc = (H-I)/N).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "htkio/base/report.h"
#include "htkio/labels/label.h"
#include "tests/support/testing.h"
#include "transcription/scoring/scorer.h"

using namespace ghtk;

namespace {

Transcription words(const std::string& text) {
  return parse_label_text(text, "x.lab", LabelFormat::HTK);
}

std::string score(const ScoringOptions& o, const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::string out;
  Reporter rep("HResults", &out, 0);
  ScoringOptions fixed = o;
  fixed.date = "Thu Jan  1 00:00:00 2026\n";
  ResultsScorer s(fixed, {"a", "b", "c", "d"}, rep);
  int n = 0;
  for (const auto& [ref, rec] : pairs) {
    const std::string name = "f" + std::to_string(++n);
    s.add_rec_id(name + ".rec");
    s.match(name + ".rec", name + ".lab", words(rec), words(ref));
  }
  s.finish(n, false);
  return out;
}

}  // namespace

TEST(Scorer, HitsSubstitutionsDeletionsInsertions) {
  // f1: a b c d / a x c d e: 3 hits, 1 substitution (b->x), 1 insertion.
  // f2: a b / a: 1 hit, 1 deletion.  N = 6.
  const std::string out = score({}, {{"a\nb\nc\nd\n", "a\nx\nc\nd\ne\n"}, {"a\nb\n", "a\n"}});
  EXPECT_NE(out.find("SENT: %Correct=0.00 [H=0, S=2, N=2]"), std::string::npos) << out;
  EXPECT_NE(out.find("WORD: %Corr=66.67, Acc=50.00 [H=4, D=1, S=1, I=1, N=6]"), std::string::npos)
      << out;
}

TEST(Scorer, EquivalentLabelsAreHits) {
  ScoringOptions o;
  o.equivalences = {{"a", "x"}};
  const std::string out = score(o, {{"a\nb\n", "x\nb\n"}});
  EXPECT_NE(out.find("SENT: %Correct=100.00 [H=1, S=0, N=1]"), std::string::npos) << out;
  EXPECT_NE(out.find("WORD: %Corr=100.00, Acc=100.00 [H=2, D=0, S=0, I=0, N=2]"), std::string::npos)
      << out;
}

TEST(Scorer, NoTranscriptions) {
  const std::string out = score({}, {});
  EXPECT_NE(out.find("No transcriptions found"), std::string::npos) << out;
}
