// The recursive-descent parser of HTK's HMM definition language (HModel's
// GetHMMDef and friends), used by the loader in mmf_reader.cpp.
#pragma once
#include <string>

#include "hmmdefs/mmf/mmf_lexer.h"
#include "hmmdefs/model/hmmset.h"

namespace ghtk {

class Reporter;

class MmfParser {
 public:
  MmfParser(HmmSet& hs, MmfSource& src, Reporter* rep) : hs_(hs), src_(src), rep_(rep) {}

  // HTK LoadAllMacros: every macro and model of an MMF; models not in the
  // set are parsed and dropped (allow_others) or an error (7030); with
  // adopt_models they are added to the set instead.
  void load_all_macros(int fidx, bool allow_others, bool adopt_models);
  // The body of a single-model file: optional ~o and ~h "name", then the
  // model (HTK LoadHMMSet's per-file part).
  void load_model_file(HmmDef& hmm);
  // HTK LoadInputXForm for HHEd's XF: the ~j macros of a transform file,
  // or its one transform without a header, defined as macro `name`
  // unless the set already has it; returns macro `name`.
  InputXFormPtr load_xform_file(const std::string& name);
  // HTK LoadInputXForm with no model set (HParm's MATTRANFN): the file's
  // one transform, with or without a `~j "name"` header, named `name`.
  // A header of another type or name: HtkFatalError 999, framed as HTK's
  // LoadMat frames it.
  InputXFormPtr load_standalone_xform(const std::string& name);

  // For the readers of adaptation files (hmmdefs/adapt): the current
  // token, the next one, and a <VECSIZE>... linear transform at the token.
  const Token& token() const { return tok_; }
  void advance() { next(); }
  LinXForm lin_xform() { return get_lin_xform(); }

 private:
  void next() { tok_ = src_.get_token(); }
  bool is_macro(char type) const { return tok_.sym == Sym::Macro && tok_.macro_type == type; }
  void warn_change(bool equal, const char* what);
  void get_option(int& nstate);
  void get_options(int& nstate);
  void freeze_options(bool in_model);
  void get_hmm_def(HmmDef& hmm, int nstate);
  StatePtr get_state_info();
  void get_stream(StateInfo& si, const std::vector<short>& nmix);
  void get_mixture(StreamElem& se);
  MixPdfPtr get_mix_pdf();
  // <TMix> and <DProb> streams (mmf_parser_tied.cpp).
  void set_kind(HSetKind k, const char* kind_name);
  void get_tied_mixtures(StreamElem& se, int s, int m);
  void get_tied_weights(StreamElem& se);
  void get_discrete_weights(StreamElem& se, int m);
  bool read_repeat(short& rep, bool binary);
  VecPtr get_vector(Sym keyword, char macro_type, const char* what);
  TriMatPtr get_covar();
  TransPtr get_trans_mat();
  MacroEntry& get_structure(char type);
  // Input transforms (mmf_parser_xform.cpp).
  std::vector<float> get_floats(int n, const char* what);
  std::vector<float> get_bias();
  XFormBlock get_transform();
  void get_block_info(LinXForm& xf);
  LinXForm get_lin_xform();
  InputXFormPtr get_input_xform();
  void get_option_input_xform();
  void define_input_xform(const std::string& name, int fidx);

  HmmSet& hs_;
  MmfSource& src_;
  Reporter* rep_;
  Token tok_;
  int nstate_ = 0;   // <NUMSTATES> given in a ~o macro
};

}  // namespace ghtk
