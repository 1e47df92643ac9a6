#include "hmmdefs/mmf/mmf_parser.h"

#include <cmath>

#include "htkio/base/error.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {
constexpr int kMaxStreams = 9;  // HTK SMAX - 1

bool is_option_sym(Sym s) {
  return s == Sym::ParmKindSym || s == Sym::InvDiagC || s == Sym::HmmSetId ||
         s == Sym::InputXForm || s == Sym::ParentXForm || s == Sym::ProjSize ||
         (s >= Sym::NumStates && s <= Sym::XFormC);
}
}  // namespace

void MmfParser::warn_change(bool equal, const char* what) {
  if (!equal && hs_.opts.frozen && rep_) rep_->warning(-7032, strf("OWarn: change HMM Set %s", what));
}

// One option keyword and its value; leaves the next token in tok_.
void MmfParser::get_option(int& nstate) {
  HmmOptions& o = hs_.opts;
  short v = 0;
  switch (tok_.sym) {
    case Sym::NumStates:
      if (!src_.read_short(v, tok_.binary)) src_.error("NumStates Expected");
      nstate = v;
      break;
    case Sym::ParmKindSym:
      warn_change(o.parm_kind == tok_.pkind, "parmKind");
      o.parm_kind = tok_.pkind;
      break;
    case Sym::NullD: case Sym::PoissonD: case Sym::GammaD: case Sym::RelD: case Sym::GenD: {
      auto dk = static_cast<DurKind>(static_cast<int>(tok_.sym) - static_cast<int>(Sym::NullD));
      warn_change(o.dur_kind == dk, "durKind");
      o.dur_kind = dk;
      break;
    }
    case Sym::HmmSetId:
      if (!src_.read_string(o.hmm_set_id)) src_.error("HMM identifier expected");
      break;
    case Sym::VecSize:
      if (!src_.read_short(v, tok_.binary) || v < 0) src_.error("Vector Size Expected");
      warn_change(o.vec_size == v, "vecSize");
      o.vec_size = v;
      break;
    case Sym::StreamInfo: {
      if (!src_.read_short(v, tok_.binary)) src_.error("Num Streams Expected");
      if (v > kMaxStreams) src_.error("Stream limit exceeded");
      if (v < 1) src_.error("Num Streams Expected");
      std::vector<int> w(v);
      for (int& x : w) {
        short s = 0;
        if (!src_.read_short(s, tok_.binary) || s < 1) src_.error("Stream Widths Expected");
        x = s;
      }
      warn_change(o.num_streams() == v, "swidth[0]");
      o.swidth = w;
      break;
    }
    case Sym::DiagC: case Sym::FullC: case Sym::XFormC: case Sym::InvDiagC: case Sym::LltC: {
      CovKind ck = tok_.sym == Sym::DiagC    ? CovKind::Diag
                   : tok_.sym == Sym::FullC  ? CovKind::Full
                   : tok_.sym == Sym::XFormC ? CovKind::XForm
                   : tok_.sym == Sym::InvDiagC ? CovKind::InvDiag
                                               : CovKind::LLT;
      warn_change(o.cov_kind == ck, "covKind");
      o.cov_kind = ck;
      break;
    }
    case Sym::InputXForm:
      get_option_input_xform();
      return;  // the transform's parser has read the next token
    case Sym::ParentXForm: case Sym::ProjSize:
      src_.error(strf("GetOption: <%s> (adaptation transforms) is not supported", sym_name(tok_.sym)));
    default:
      src_.error("GetOption: Ilegal Option Symbol");
  }
  next();
}

// ~o: a run of options, then the options are fixed if complete.
void MmfParser::get_options(int& nstate) {
  nstate = 0;
  next();
  while (is_option_sym(tok_.sym)) {
    int p = 0;
    get_option(p);
    if (p > nstate) nstate = p;
  }
  freeze_options(false);
}

// HTK FreezeOptions. HTK only prints these errors and goes on; without a
// vector size it then crashes inside a model, so there it is fatal here.
void MmfParser::freeze_options(bool in_model) {
  HmmOptions& o = hs_.opts;
  if (o.frozen) return;
  if (o.vec_size == 0) {
    int sum = 0;
    for (int w : o.swidth) sum += w;
    if (o.swidth.empty() || o.swidth[0] <= 0) {
      if (in_model) raise(7032, "FreezeOptions: vecSize not set (model in " + src_.name() + ")");
      if (rep_) rep_->warning(-7032, "FreezeOptions: vecSize not set");
      return;
    }
    o.vec_size = sum;
  }
  if (o.swidth.empty()) o.swidth = {o.vec_size};
  if (o.parm_kind == 0) {
    if (rep_) rep_->warning(-7032, "FreezeOptions: parmKind not set");
    return;
  }
  o.frozen = true;
}

MacroEntry& MmfParser::get_structure(char type) {
  std::string name;
  if (!src_.read_string(name)) raise(7013, "GetStructure: cannot read macro name at " + src_.position());
  MacroEntry* m = hs_.find_macro(type, name);
  if (!m) raise(7035, strf("GetStructure: no macro %s, type %c exists (at ", name.c_str(), type) + src_.position() + ")");
  return *m;
}

// <MEAN>, <VARIANCE>, <SWEIGHTS>, <DURATION> n v1..vn, or a macro reference.
VecPtr MmfParser::get_vector(Sym keyword, char macro_type, const char* what) {
  VecPtr v;
  if (tok_.sym == keyword) {
    short n = 0;
    if (!src_.read_short(n, tok_.binary) || n < 1) src_.error(strf("Size of %s expected", what));
    v = std::make_shared<ParamVec>();
    v->v.resize(n);
    if (!src_.read_floats(v->v.data(), n, tok_.binary)) src_.error(strf("%s expected", what));
  } else if (is_macro(macro_type)) {
    v = get_structure(macro_type).vec;
  } else {
    src_.error(strf("<%s> symbol expected", sym_name(keyword)));
  }
  next();
  return v;
}

TriMatPtr MmfParser::get_covar() {
  TriMatPtr m;
  if (tok_.sym == Sym::InvCovar || tok_.sym == Sym::LltCovar) {
    short n = 0;
    if (!src_.read_short(n, tok_.binary) || n < 1) src_.error("Size of Inv Covariance expected");
    if (!src_.can_hold(static_cast<size_t>(n) * (n + 1) / 2, tok_.binary))
      src_.error("Inverse/LLT Covariance Matrix expected");
    m = std::make_shared<TriMat>();
    m->n = n;
    m->v.resize(static_cast<size_t>(n) * (n + 1) / 2);
    // The file holds the upper triangle by rows, i.e. ours by columns.
    for (int j = 0; j < n; ++j)
      for (int i = j; i < n; ++i)
        if (!src_.read_float(m->at(i, j), tok_.binary)) src_.error("Inverse/LLT Covariance Matrix expected");
  } else if (is_macro('i') || is_macro('c')) {
    m = get_structure(tok_.macro_type).tri;
  } else {
    src_.error("<InvCovar>/<LLTCovar> symbol expected in GetCovar");
  }
  next();
  return m;
}

TransPtr MmfParser::get_trans_mat() {
  TransPtr t;
  if (tok_.sym == Sym::TransP) {
    short n = 0;
    if (!src_.read_short(n, tok_.binary)) src_.error("Size of Transition matrix expected");
    if (n < 1) raise(7031, strf("GetTransMat: Bad size of transition matrix: %d in ", n) + src_.name());
    if (!src_.can_hold(static_cast<size_t>(n) * n, tok_.binary)) src_.error("Transition Matrix expected");
    t = std::make_shared<TransMat>();
    t->n = n;
    t->logp.resize(static_cast<size_t>(n) * n);
    std::vector<float>& m = t->logp;
    if (!src_.read_floats(m.data(), n * n, tok_.binary)) src_.error("Transition Matrix expected");
    if (!hs_.allow_tee && m[n - 1] > 0.0f) {  // no entry->exit (tee) transition
      float sum = 0.0f;
      m[n - 1] = 0.0f;
      for (int j = 0; j < n - 1; ++j) sum += m[j];
      for (int j = 0; j < n - 1; ++j) m[j] /= sum;
    }
    for (int i = 0; i < n - 1; ++i) {  // to logs, in float as HTK
      float sum = 0.0f;
      for (int j = 0; j < n; ++j) {
        float& p = m[i * n + j];
        sum += p;
        p = p <= MINLARG ? static_cast<float>(LZERO) : static_cast<float>(std::log(static_cast<double>(p)));
      }
      if (!(sum >= 0.99f && sum <= 1.01f))  // also catches NaN
        raise(7031, strf("GetTransMat: Bad Trans Mat Sum in Row %d (sum %e) at ", i + 1, sum) + src_.position());
    }
    for (int j = 0; j < n; ++j) m[(n - 1) * n + j] = static_cast<float>(LZERO);
  } else if (is_macro('t')) {
    t = get_structure('t').trans;
  } else {
    src_.error("<TransP> symbol expected in GetTransMat");
  }
  next();
  return t;
}

MixPdfPtr MmfParser::get_mix_pdf() {
  if (is_macro('m')) {
    MixPdfPtr p = get_structure('m').mix;
    next();
    return p;
  }
  auto mp = std::make_shared<MixPdf>();
  mp->mean = get_vector(Sym::Mean, 'u', "Mean Vector");
  CovKind global = hs_.opts.cov_kind;
  auto set_kind = [&](CovKind k, const char* name) {
    if (global != k && global != CovKind::Null)
      raise(7032, strf("GetMixPDF: trying to change global cov type to %s at ", name) + src_.position());
    mp->ckind = k;
  };
  if (tok_.sym == Sym::Variance || is_macro('v')) {
    mp->var = get_vector(Sym::Variance, 'v', "Variance Vector");
    set_kind(CovKind::Diag, "DiagC");
  } else if (tok_.sym == Sym::InvCovar || is_macro('i')) {
    mp->inv = get_covar();
    set_kind(CovKind::Full, "FullC");
  } else if (tok_.sym == Sym::LltCovar || is_macro('c')) {
    mp->inv = get_covar();
    set_kind(CovKind::LLT, "LLTC");
  } else if (tok_.sym == Sym::XForm || is_macro('x')) {
    src_.error("GetMixPDF: <XForm> covariances are not supported");
  } else {
    src_.error("Variance or Xform expected in GetMixPDF");
  }
  if (tok_.sym == Sym::GConst) {
    if (!src_.read_float(mp->gconst, tok_.binary)) src_.error("GConst value expected");
    next();
  }
  return mp;
}

void MmfParser::get_mixture(StreamElem& se) {
  short m = 1;
  float w = 1.0f;
  if (tok_.sym == Sym::Mixture) {
    bool bin = tok_.binary;
    if (!src_.read_short(m, bin)) src_.error("Mixture Index expected");
    if (m < 1 || m > se.num_mix()) src_.error("Mixture index out of range");
    if (!src_.read_float(w, bin)) src_.error("Mixture Weight expected");
    next();
  }
  se.mix[m - 1].weight = w;
  se.mix[m - 1].pdf = get_mix_pdf();
}

void MmfParser::get_stream(StateInfo& si, const std::vector<short>& nmix) {
  int nstreams = hs_.opts.num_streams();
  short s = 1;
  if (tok_.sym == Sym::Stream) {
    if (!src_.read_short(s, tok_.binary)) src_.error("Stream Index expected");
    if (s < 1 || s > nstreams) src_.error("Stream Index out of range");
    next();
  }
  StreamElem& se = si.streams[s - 1];
  if (tok_.sym == Sym::TMix) {
    set_kind(HSetKind::Tied, "TIEDHS");
    get_tied_mixtures(se, s, nmix[s - 1]);
    return;
  }
  if (tok_.sym == Sym::DProb) {
    set_kind(HSetKind::Discrete, "DISCRETEHS");
    get_discrete_weights(se, nmix[s - 1]);
    return;
  }
  se.mix.assign(nmix[s - 1], MixtureElem{});
  get_mixture(se);
  while (tok_.sym == Sym::Mixture) get_mixture(se);
  // Components the file leaves out: HTK's empty (zero-weight) Gaussians.
  int width = hs_.opts.swidth[s - 1];
  for (MixtureElem& me : se.mix)
    if (!me.pdf) {
      me.pdf = std::make_shared<MixPdf>();
      me.pdf->mean = std::make_shared<ParamVec>();
      me.pdf->mean->v.assign(width, 0.0f);
      me.pdf->var = std::make_shared<ParamVec>();
      me.pdf->var->v.assign(width, 1.0f);
      me.weight = 0.0f;
    }
}

StatePtr MmfParser::get_state_info() {
  if (is_macro('s')) {
    StatePtr p = get_structure('s').state;
    next();
    return p;
  }
  int nstreams = hs_.opts.num_streams();
  std::vector<short> nmix(nstreams, 1);
  if (tok_.sym == Sym::NumMixes) {
    for (short& m : nmix)
      if (!src_.read_short(m, tok_.binary) || m < 1) src_.error("Num Mix in Each Stream expected");
    next();
  }
  auto si = std::make_shared<StateInfo>();
  si->streams.resize(nstreams);
  if (tok_.sym == Sym::SWeights || is_macro('w')) {
    si->weights = get_vector(Sym::SWeights, 'w', "Stream Weights");
    if (si->weights->size() != nstreams) src_.error("Incorrect number of stream weights");
  }
  get_stream(*si, nmix);
  while (tok_.sym == Sym::Stream) get_stream(*si, nmix);
  if (tok_.sym == Sym::Duration || is_macro('d')) si->dur = get_vector(Sym::Duration, 'd', "Duration Vector");
  if (nstreams > 1 && !si->weights) {
    si->weights = std::make_shared<ParamVec>();
    si->weights->v.assign(nstreams, 1.0f);
  }
  return si;
}

void MmfParser::get_hmm_def(HmmDef& hmm, int nstate) {
  if (tok_.sym != Sym::BeginHmm) src_.error("<BeginHMM> symbol expected");
  next();
  if (tok_.sym == Sym::Use) {  // V1 "<USE> name" clause, ignored as HTK does
    std::string dummy;
    if (!src_.read_string(dummy)) raise(7013, "GetHMMDef: cannot read USE macro name at " + src_.position());
    next();
  }
  int n = 0;
  while (tok_.sym != Sym::State) {
    get_option(n);
    if (n > nstate) nstate = n;
  }
  freeze_options(true);
  if (nstate == 0) src_.error("NumStates not set");
  if (nstate < 2) src_.error("NumStates must be at least 2");
  hmm.num_states = nstate;
  hmm.states.assign(nstate, nullptr);
  hmm.trans.reset();
  hmm.dur.reset();
  while (tok_.sym == Sym::State) {
    short i = 0;
    if (!src_.read_short(i, tok_.binary)) src_.error("States index expected");
    if (i < 2 || i >= nstate) src_.error("State index out of range");
    next();
    hmm.states[i - 1] = get_state_info();
  }
  if (tok_.sym == Sym::TransP || is_macro('t')) {
    hmm.trans = get_trans_mat();
    if (hmm.trans->n != nstate)
      raise(7030, strf("GetHMMDef: Trans Mat Dimensions not %d x %d in ", nstate, nstate) + src_.name());
  } else {
    src_.error("Transition Matrix Missing");
  }
  if (tok_.sym == Sym::Duration || is_macro('d')) hmm.dur = get_vector(Sym::Duration, 'd', "Duration Vector");
  if (tok_.sym != Sym::EndHmm) src_.error("<EndHMM> symbol expected");
  next();
}

void MmfParser::load_all_macros(int fidx, bool allow_others, bool adopt_models) {
  next();
  while (tok_.sym != Sym::Eof) {
    if (tok_.sym != Sym::Macro) src_.error("LoadAllMacros: Macro sym expected");
    char type = tok_.macro_type;
    if (type == 'o') {
      get_options(nstate_);
      continue;
    }
    std::string name;
    if (!src_.read_string(name)) src_.error("LoadAllMacros: Macro name expected");
    if (type == 'h') {
      MacroEntry* m = hs_.find_macro('h', name);
      if (!m && adopt_models) {
        hs_.add_hmm(name, name);
        m = hs_.find_macro('h', name);
      }
      next();
      if (m) {
        get_hmm_def(*m->hmm, nstate_);
        m->fidx = fidx;
      } else {
        if (!allow_others)
          raise(7030, "LoadAllMacros: phys HMM " + name + " unexpected in " + src_.name());
        // Parsed for syntax and dropped; its options do not leak into the set.
        HmmOptions saved = hs_.opts;
        HmmDef dropped;
        get_hmm_def(dropped, nstate_);
        hs_.opts = saved;
      }
      continue;
    }
    if (type == 'j') {  // input transforms come before the options
      next();
      define_input_xform(name, fidx);
      continue;
    }
    if (!hs_.opts.frozen)
      raise(7032, strf("CheckOptions: options not set in HMM Set (the ~o options must come before ~%c \"%s\" in ",
                       type, name.c_str()) + src_.name() + ")");
    next();
    MacroEntry body;  // the structure, named once it is complete
    switch (type) {
      case 's': body.state = get_state_info(); break;
      case 'm': body.mix = get_mix_pdf(); break;
      case 'u': body.vec = get_vector(Sym::Mean, 'u', "Mean Vector"); break;
      case 'v': body.vec = get_vector(Sym::Variance, 'v', "Variance Vector"); break;
      case 'w': body.vec = get_vector(Sym::SWeights, 'w', "Stream Weights"); break;
      case 'd': body.vec = get_vector(Sym::Duration, 'd', "Duration Vector"); break;
      case 'i': case 'c': body.tri = get_covar(); break;
      case 't': body.trans = get_trans_mat(); break;
      default:
        raise(7037, strf("LoadAllMacros: macro type ~%c (adaptation/transform) not supported in ", type) + src_.name());
    }
    hs_.define_macro(type, name, fidx, body);
  }
}

void MmfParser::load_model_file(HmmDef& hmm) {
  int nstate = 0;
  next();
  while (tok_.sym == Sym::Macro) {
    if (tok_.macro_type == 'o') {
      get_options(nstate);
    } else if (tok_.macro_type == 'h') {
      std::string name;
      if (!src_.read_string(name)) src_.error("LoadHMMSet: Macro name failed");
      if (name != hmm.name) src_.error("LoadHMMSet: Inconsistent HMM macro name " + name + " (expected " + hmm.name + ")");
      next();
    } else {
      src_.error("LoadHMMSet: Unexpected macro in HMM def file");
    }
  }
  get_hmm_def(hmm, nstate);
}

}  // namespace ghtk
