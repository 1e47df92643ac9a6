// Tokens of HTK's HMM definition language, text and binary, and the
// reading of numbers and names in either form. A keyword is "<NAME>"
// (case-insensitive) in text or ':' plus one symbol byte in binary; the
// numbers after a binary keyword are big-endian binary (natural order if
// NATURALREADORDER), after a text keyword they are text.
#pragma once
#include <cstdint>
#include <string>

#include "hmmdefs/model/hmmset.h"

namespace ghtk {

// HTK's symbol codes: these are the bytes of the binary form.
enum class Sym : uint8_t {
  BeginHmm = 0, Use, EndHmm, NumMixes, NumStates, StreamInfo, VecSize,
  NullD, PoissonD, GammaD, RelD, GenD,
  DiagC, FullC, XFormC,
  State, TMix, Mixture, Stream, SWeights,
  Mean, Variance, InvCovar, XForm, GConst,
  Duration, InvDiagC, TransP, DProb, LltC, LltCovar,
  ProjSize,
  XFormKind = 90, ParentXForm, NumXForms, XFormSet,
  LinXForm, Offset, Bias, LogDet, BlockInfo, Block, BaseClass,
  Class, XFormWgtSet, ClassXForm, MmfIdMask, Parameters,
  NumClasses, AdaptKind, PreQual, InputXForm,
  RClass = 110, RegTree, Node, TNode,
  HmmSetId = 119,
  ParmKindSym = 120,
  Macro, Eof, Null
};

// "BEGINHMM" etc.; "" for codes without a keyword.
const char* sym_name(Sym s);

struct Token {
  Sym sym = Sym::Null;
  bool binary = false;       // the keyword was in binary form
  ParmKind pkind = 0;        // when sym == ParmKindSym
  char macro_type = ' ';     // when sym == Macro
};

// A whole definition file in memory with a read position.
class MmfSource {
 public:
  MmfSource(std::string name, std::string data, bool natural_order)
      : name_(std::move(name)), data_(std::move(data)), natural_(natural_order) {}

  const std::string& name() const { return name_; }
  // Throws HtkError 7050 "message at line L/col C in FILE".
  [[noreturn]] void error(const std::string& message) const;
  std::string position() const;

  // The next token (HTK GetToken); errors for an unknown keyword.
  Token get_token();
  // A macro or model name (HTK ReadString: quotes and escapes).
  bool read_string(std::string& s);
  // Numbers after a keyword; false if none could be read.
  bool read_short(short& v, bool binary);
  bool read_int(int& v, bool binary);  // 4 bytes in binary (transforms)
  bool read_float(float& v, bool binary);
  bool read_floats(float* v, int n, bool binary);
  // One raw character (-1 at the end) and putting it back: the run-length
  // forms of <TMix> and <DProb> ("w*n", binary repeat bytes).
  int read_char() { return get(); }
  void unread_char() { unget(); }
  // False if the rest of the file is too short to hold n numbers, so that
  // a corrupt size cannot make us allocate gigabytes.
  // The whole text and the read position (item lists in base classes are
  // parsed from the text by hmmdefs/model/itemlist.h).
  const std::string& text() const { return data_; }
  size_t offset() const { return pos_; }
  void seek(size_t pos) { pos_ = pos; }
  bool can_hold(size_t n, bool binary) const {
    size_t left = pos_ < data_.size() ? data_.size() - pos_ : 0;
    return n <= (binary ? left / 4 : left);
  }

 private:
  int get() { return pos_ < data_.size() ? static_cast<unsigned char>(data_[pos_++]) : -1; }
  void unget() { if (pos_ > 0) --pos_; }
  bool read_u32(uint32_t& u);  // 4 binary bytes in the file's order
  bool read_long(long& v);     // a text integer

  std::string name_;
  std::string data_;
  size_t pos_ = 0;
  bool natural_;
};

}  // namespace ghtk
