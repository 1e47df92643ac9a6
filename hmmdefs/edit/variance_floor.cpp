#include "hmmdefs/edit/variance_floor.h"

#include <cctype>
#include <unordered_set>
#include <vector>

#include "hmmdefs/edit/edit_trace.h"
#include "hmmdefs/model/likelihood.h"
#include "htkio/base/error.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

void require_continuous(const HmmSet& hs, const char* who) {
  if (hs.kind == HSetKind::Tied || hs.kind == HSetKind::Discrete)
    raise(2640, strf("%s: Only possible for continuous models", who));
}

// The ~v "varFloor<s>" vector, made (zeros, in the last MMF) if missing.
ParamVec& floor_macro(HmmSet& hs, int s, bool* existed = nullptr) {
  const std::string mac = strf("varFloor%d", s);
  if (MacroEntry* m = hs.find_macro('v', mac)) {
    if (existed) *existed = true;
    return *m->vec;
  }
  if (existed) *existed = false;
  MacroEntry body;
  body.vec = std::make_shared<ParamVec>();
  body.vec->v.assign(hs.opts.swidth[s - 1], 0.0f);
  return *hs.define_macro('v', mac, static_cast<int>(hs.mmfs.size()), body).vec;
}

void apply_or_warn(HmmSet& hs, bool apply, const char* who, Reporter& rep) {
  if (apply) apply_var_floor(hs);
  else rep.warning(7023, strf("%s: variance floors have not been applied to mixes", who));
}

// One state's contribution to FA: occ times the variance of each stream's
// mixture, added to acc. Returns the width of its last stream (HTK's l).
int add_state_variance(const StateInfo& si, float occ, std::vector<std::vector<double>>& acc) {
  int l = 0;
  for (size_t s = 0; s < si.streams.size(); ++s) {
    const StreamElem& ste = si.streams[s];
    l = static_cast<int>(acc[s].size());
    for (int k = 0; k < l; ++k) {
      if (ste.num_mix() > 1) {
        double rvar = 0.0, rmean = 0.0;
        for (const MixtureElem& me : ste.mix) {
          const float w = me.weight, v = me.pdf->var->v[k], m = me.pdf->mean->v[k];
          rvar += w * (v + m * m);
          rmean += w * m;
        }
        rvar -= rmean * rmean;
        acc[s][k] += rvar * occ;
      } else {
        acc[s][k] += ste.mix[0].pdf->var->v[k] * occ;
      }
    }
  }
  return l;
}

}  // namespace

void floor_variances_by_average(HmmSet& hs, const std::unordered_map<const StateInfo*, float>& occ,
                                float scale, bool apply, Reporter& rep) {
  require_continuous(hs, "FloorAverageCommand");
  if (hs.opts.cov_kind != CovKind::Diag && hs.opts.cov_kind != CovKind::Null)
    raise(2640, "FloorAverageCommand: Only implemented for DIAGC models");
  const int S = hs.opts.num_streams();
  std::vector<std::vector<double>> acc(S);
  for (int s = 0; s < S; ++s) acc[s].assign(hs.opts.swidth[s], 0.0);
  double occ_acc = 0.0;
  int l = 0;
  std::unordered_set<const StateInfo*> seen;
  for (const HmmDef* h : hs.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i) {
      const StateInfo* si = h->states[i].get();
      if (!seen.insert(si).second) continue;
      auto o = occ.find(si);
      const float x = o == occ.end() ? 0.0f : o->second;
      occ_acc += x;
      l = add_state_variance(*si, x, acc);
    }
  for (int s = 1; s <= S; ++s) {
    for (double& a : acc[s - 1]) a /= occ_acc;
    bool existed = false;
    ParamVec& v = floor_macro(hs, s, &existed);
    if (existed && v.size() != hs.opts.swidth[s - 1])
      raise(7023, strf("FloorAverageCommand: Macro varFloor%d has vector size %d, should be %d", s,
                       v.size(), hs.opts.swidth[s - 1]));
    // HTK sets as many elements as its last stream has.
    for (int k = 0; k < l && k < v.size() && k < static_cast<int>(acc[s - 1].size()); ++k)
      v.v[k] = static_cast<float>(acc[s - 1][k] * scale);
  }
  apply_or_warn(hs, apply, "FloorAverageCommand", rep);
}

namespace {

// HTK's ReadString/ReadInt/ReadFloat over the FV file.
struct FloorFile {
  const std::string& text;
  size_t pos = 0;
  void skip_space() {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
  }
  bool string(std::string& out) {
    skip_space();
    std::optional<std::string> s = parse_string(text, pos);
    if (!s) return false;
    out = *s;
    return true;
  }
  bool word(std::string& out) {
    skip_space();
    const size_t b = pos;
    while (pos < text.size() && !std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    out = text.substr(b, pos - b);
    return !out.empty();
  }
};

// One ~v macro of the FV file: a varFloor vector is read into the set.
void read_floor(HmmSet& hs, FloorFile& f, const std::string& file, Reporter& rep) {
  const std::string bad = strf("FloorVectorCommand: cannot parse file %s", file.c_str());
  std::string name;
  if (!f.string(name)) raise(2613, bad);
  if (name.size() < 8 || name.compare(0, 8, "varFloor") != 0) return;
  const char h = name.size() > 8 ? name[8] : '\0';
  const int s = h - '0';
  if (s < 1 || s > hs.opts.num_streams())
    raise(2613, strf("FloorVectorCommand: undefined stream %d in HMM set", s));
  const std::string mac = std::string("varFloor") + h;
  if (rep.tracing(T_BID)) rep.printf("loading vector %s\n", mac.c_str());
  ParamVec& v = floor_macro(hs, s);
  std::string tok;
  if (!f.string(tok)) raise(2613, bad);
  for (char& c : tok) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (tok != "<variance>") raise(2613, "FloorVectorCommand: variance vector expected");
  std::optional<long> n;
  if (f.word(tok)) n = parse_long(tok);
  if (!n) raise(2613, bad);
  if (*n != hs.opts.swidth[s - 1])
    raise(2613, strf("FloorVectorCommand: stream width mismatch (stream %d)", s));
  v.v.resize(*n);
  for (long k = 0; k < *n; ++k) {
    std::optional<double> x;
    if (f.word(tok)) x = parse_double(tok);
    if (!x) raise(2613, "FloorVectorCommand: cannot load variance vector");
    v.v[k] = static_cast<float>(*x);
  }
}

}  // namespace

void load_variance_floors(HmmSet& hs, const std::string& text, const std::string& file, bool apply,
                          Reporter& rep) {
  require_continuous(hs, "FloorVectorCommand");
  FloorFile f{text};
  for (;;) {
    const size_t tilde = text.find('~', f.pos);
    if (tilde == std::string::npos || tilde + 1 >= text.size()) break;
    f.pos = tilde + 2;
    if (std::tolower(static_cast<unsigned char>(text[tilde + 1])) == 'v') read_floor(hs, f, file, rep);
  }
  apply_or_warn(hs, apply, "FloorVectorCommand", rep);
}

}  // namespace ghtk
