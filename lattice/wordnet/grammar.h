// HParse: compiles an HTK grammar (the EBNF of the HTK Book: $var = ...;
// | ( ) [ ] { } < > << >> % and /* */ comments) into an SLF word network.
//
// The network is built the way HTK 3.4.1 builds it (glue nodes, shared
// link sets, glue removal), so the SLF written for it is byte-identical to
// HTK's: a word node whose successor set is shared by several nodes gets a
// !NULL node in front of that set, and links carry l = -log(#successors).
#pragma once
#include <string>

#include "htkio/base/error.h"
#include "htkio/base/report.h"
#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"

namespace ghtk {

// A syntax error with its position (1-based line and column of the symbol
// where parsing stopped) and the text of that line, for a caret display.
class GrammarError : public HtkError {
 public:
  GrammarError(int code, const std::string& text, int line, int column, std::string line_text)
      : HtkError(code, text), line_(line), column_(column), line_text_(std::move(line_text)) {}
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& line_text() const { return line_text_; }
  // The line and a caret under the column, as HTK prints before the error.
  std::string caret() const;

 private:
  int line_, column_;
  std::string line_text_;
};

struct GrammarOptions {
  // HTK V1.x compatibility (-c): WD_BEGIN%word ... WD_END%word brackets a
  // word's models; the words become nodes and a dictionary is generated.
  bool compat = false;
};

struct CompiledGrammar {
  Lattice lattice;
  Dictionary dict;        // compat mode only
  int num_word_begin = 0; // WD_BEGIN nodes found (compat mode)
};

// Compiles grammar text. Throws GrammarError (3150) on syntax errors and
// HtkError (3130 undefined variable, 3131 bad network) otherwise; warnings
// (duplicate words in compat mode) go to rep if given.
CompiledGrammar compile_grammar(const std::string& text, const std::string& origin,
                             const GrammarOptions& opt = {}, Reporter* rep = nullptr);

}  // namespace ghtk
