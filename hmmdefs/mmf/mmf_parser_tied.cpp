// Tied-mixture (<TMix>) and discrete (<DProb>) streams of HTK's HMM
// definition language. Both list one number per component with runs
// compressed: text "w*n" is w repeated n times; binary marks a repeated
// value (tied: weight - 2, i.e. negative; discrete: the short's top bit)
// and follows it with the count in one byte.
#include "hmmdefs/mmf/mmf_parser.h"

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

// The first <TMix> or <DProb> decides the set's kind; a set cannot mix them.
void MmfParser::set_kind(HSetKind k, const char* kind_name) {
  if (hs_.kind == HSetKind::Plain) hs_.kind = k;
  if (hs_.kind != k) raise(7032, strf("GetStream: change to %s from other than PLAINHS", kind_name));
}

// The text form's "*n" after a number, if there is one.
bool MmfParser::read_repeat(short& rep, bool binary) {
  if (binary) {
    int c = src_.read_char();
    rep = static_cast<short>(c < 0 ? 0 : c);
    return true;
  }
  int c = src_.read_char();
  if (c != '*') {
    if (c >= 0) src_.unread_char();
    rep = 0;
    return true;
  }
  return src_.read_short(rep, false);
}

// <TMix> NAME weights: the pool is ~m "NAME1".."NAMEM", fixed by the
// first state that names it.
void MmfParser::get_tied_mixtures(StreamElem& se, int s, int m) {
  std::string name;
  if (!src_.read_string(name)) src_.error("Tied Mix macro name expected");
  if (hs_.tied_pools.size() < static_cast<size_t>(hs_.opts.num_streams()))
    hs_.tied_pools.resize(hs_.opts.num_streams());
  TiedPool& pool = hs_.tied_pools[s - 1];
  if (pool.name.empty()) {
    pool.name = name;
    for (int i = 1; i <= m; ++i) {
      MacroEntry* e = hs_.find_macro('m', name + std::to_string(i));
      if (!e) raise(7035, strf("GetTiedMixtures: Unknown tied mix macro name %s%d", name.c_str(), i));
      pool.mixes.push_back(e->mix);
    }
  } else if (pool.name != name) {
    src_.error("Bad Generic ~m Macro Name in TMix");
  } else if (static_cast<int>(pool.mixes.size()) != m) {
    src_.error("Inconsistent Num Mixtures in TMix");
  }
  se.mix.assign(m, MixtureElem{});
  for (int i = 0; i < m; ++i) se.mix[i].pdf = pool.mixes[i];
  get_tied_weights(se);
}

void MmfParser::get_tied_weights(StreamElem& se) {
  bool bin = tok_.binary;
  float w = 0.0f;
  short rep = 0;
  for (MixtureElem& me : se.mix) {
    if (rep > 0) {
      --rep;
    } else {
      if (!src_.read_float(w, bin)) src_.error(bin ? "Tied Weight expected" : "Discrete Weight expected");
      if (!bin || w < 0.0f) {
        if (!read_repeat(rep, bin)) src_.error("Discrete Repeat Count expected");
        if (bin) w += 2.0f;
        --rep;
      }
    }
    me.weight = w;
  }
  next();
}

void MmfParser::get_discrete_weights(StreamElem& se, int m) {
  bool bin = tok_.binary;
  se.mix.clear();
  se.dprob.assign(m, 0);
  short w = 0, rep = 0;
  for (short& d : se.dprob) {
    if (rep > 0) {
      --rep;
    } else {
      if (!src_.read_short(w, bin)) src_.error("Discrete Weight expected");
      if (!bin || w < 0) {
        if (!read_repeat(rep, bin)) src_.error("Discrete Repeat Count expected");
        if (bin) w &= 077777;
        --rep;
      }
    }
    d = w;
  }
  next();
}

}  // namespace ghtk
