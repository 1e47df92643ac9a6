// Reading back what HResults printed: the WORD line of the overall results
// and the -p confusion matrix, so that the report quotes HResults' own
// figures.
#pragma once
#include <string>
#include <vector>

namespace ghtk::grasp {

struct WordResults {
  double correct = 0, accuracy = 0;  // %Corr, Acc
  int hits = 0, deletions = 0, substitutions = 0, insertions = 0, total = 0;
};

// Parses "WORD: %Corr=82.61, Acc=69.57 [H=38, D=1, S=7, I=6, N=46]".
// origin names the text in errors; throws HtkError 5010 when no WORD line
// is found.
WordResults parse_word_results(const std::string& text, const std::string& origin);

struct Confusion {
  std::vector<std::string> columns;  // recognised labels
  std::vector<std::string> rows;     // reference labels
  std::vector<std::vector<int>> counts;  // rows x columns
  std::vector<int> deletions;        // per row
  std::vector<int> insertions;       // per column
};

// Parses the "Confusion Matrix" block of HResults -p (labels written down
// the columns, one row per reference label, the Del column and the Ins
// row). Throws HtkError 5010 when there is no matrix or it is malformed.
Confusion parse_confusion(const std::string& text, const std::string& origin);

}  // namespace ghtk::grasp
