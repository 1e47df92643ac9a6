#include "hmmdefs/model/hmmset.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "htkio/base/error.h"

namespace ghtk {

namespace {
constexpr uint32_t kMacHashSize = 250007;  // HTK MACHASHSIZE

std::string key_of(char type, const std::string& name) { return std::string(1, type) + name; }

bool before_in_table(const MacroEntry* a, const MacroEntry* b) {
  if (a->hash != b->hash) return a->hash < b->hash;
  return a->seq > b->seq;  // HTK prepends to a bucket: newest first
}
}  // namespace

uint32_t macro_hash(const std::string& name) {
  uint32_t h = 0;
  // HTK adds plain (signed) chars, so bytes >= 128 subtract.
  for (char c : name) h = static_cast<uint32_t>(static_cast<int>(static_cast<signed char>(c))) + 31u * h;
  return h % kMacHashSize;
}

double TransMat::prob(int i, int j) const {
  float l = logp[i * n + j];
  return l < LSMALL ? 0.0 : std::exp(static_cast<double>(l));
}

void TransMat::set_prob(int i, int j, double p) {
  logp[i * n + j] = p <= MINLARG ? static_cast<float>(LZERO) : static_cast<float>(std::log(p));
}

MacroEntry& HmmSet::add_macro(char type, const std::string& name, int fidx) {
  std::string key = key_of(type, name);
  if (index_.count(key))
    raise(7036, "NewMacro: macro or model name " + name + " already exists");
  auto m = std::make_unique<MacroEntry>();
  m->type = type;
  m->name = name;
  m->fidx = fidx;
  m->hash = macro_hash(name);
  m->seq = next_seq_++;
  MacroEntry& ref = *m;
  index_[key] = m.get();
  table_.push_back(std::move(m));
  order_valid_ = false;
  return ref;
}

MacroEntry& HmmSet::define_macro(char type, const std::string& name, int fidx, const MacroEntry& body) {
  MacroEntry& m = add_macro(type, name, fidx);
  m.hmm = body.hmm;
  m.state = body.state;
  m.mix = body.mix;
  m.vec = body.vec;
  m.tri = body.tri;
  m.trans = body.trans;
  if (m.state) m.state->macro = name;
  if (m.mix) m.mix->macro = name;
  if (m.vec) m.vec->macro = name;
  if (m.tri) m.tri->macro = name;
  if (m.trans) m.trans->macro = name;
  return m;
}

MacroEntry* HmmSet::find_macro(char type, const std::string& name) {
  auto it = index_.find(key_of(type, name));
  return it == index_.end() ? nullptr : it->second;
}

const MacroEntry* HmmSet::find_macro(char type, const std::string& name) const {
  auto it = index_.find(key_of(type, name));
  return it == index_.end() ? nullptr : it->second;
}

void HmmSet::rename_macro(MacroEntry& m, const std::string& new_name) {
  if (new_name == m.name) return;
  if (index_.count(key_of(m.type, new_name)))
    raise(7036, "NewMacro: macro or model name " + new_name + " already exists");
  index_.erase(key_of(m.type, m.name));
  m.name = new_name;
  index_[key_of(m.type, new_name)] = &m;
}

void HmmSet::delete_macro(MacroEntry& m) {
  index_.erase(key_of(m.type, m.name));
  m.type = '*';
  order_valid_ = false;
}

int HmmSet::num_deleted_orphans() const {
  int n = 0;
  for (const auto& m : table_)
    if (m->type == '*' && m->fidx == 0) ++n;
  return n;
}

std::vector<MacroEntry*> HmmSet::table_order() {
  if (!order_valid_) {  // renaming keeps an entry's bucket, so only adds and deletes reorder
    order_.clear();
    for (auto& m : table_)
      if (m->type != '*') order_.push_back(m.get());
    std::sort(order_.begin(), order_.end(), before_in_table);
    order_valid_ = true;
  }
  return order_;
}

std::vector<const MacroEntry*> HmmSet::table_order() const {
  auto v = const_cast<HmmSet*>(this)->table_order();
  return {v.begin(), v.end()};
}

HmmDef* HmmSet::find_logical(const std::string& name) {
  MacroEntry* m = find_macro('l', name);
  return m ? m->hmm.get() : nullptr;
}
const HmmDef* HmmSet::find_logical(const std::string& name) const {
  const MacroEntry* m = find_macro('l', name);
  return m ? m->hmm.get() : nullptr;
}
HmmDef* HmmSet::find_physical(const std::string& name) {
  MacroEntry* m = find_macro('h', name);
  return m ? m->hmm.get() : nullptr;
}
const HmmDef* HmmSet::find_physical(const std::string& name) const {
  const MacroEntry* m = find_macro('h', name);
  return m ? m->hmm.get() : nullptr;
}

HmmDef& HmmSet::add_hmm(const std::string& logical, const std::string& physical) {
  if (find_macro('l', logical))
    raise(7036, "CreateHMM: multiple use of logical HMM name " + logical);
  MacroEntry* p = find_macro('h', physical);
  if (!p) {
    p = &add_macro('h', physical, 0);
    p->hmm = std::make_shared<HmmDef>();
    p->hmm->name = physical;
  }
  HmmPtr hmm = p->hmm;
  ++hmm->nuse;
  add_macro('l', logical, 0).hmm = hmm;
  logical_order_.push_back(logical);
  return *hmm;
}

void HmmSet::add_logical(const std::string& logical, const HmmPtr& hmm, int fidx) {
  if (find_macro('l', logical))
    raise(7036, "CreateHMM: multiple use of logical HMM name " + logical);
  ++hmm->nuse;
  add_macro('l', logical, fidx).hmm = hmm;
  logical_order_.push_back(logical);
}

void HmmSet::swap_models(const HmmSet& list) {
  for (MacroEntry* m : table_order())
    if (m->type == 'l' || m->type == 'h') delete_macro(*m);
  for (const MacroEntry* m : list.table_order())
    if (m->type == 'l' || m->type == 'h') add_macro(m->type, m->name, edit_fidx).hmm = m->hmm;
  logical_order_ = list.logical_order_;
}

std::vector<HmmDef*> HmmSet::physical_hmms() {
  std::vector<HmmDef*> out;
  for (MacroEntry* m : table_order())
    if (m->type == 'h') out.push_back(m->hmm.get());
  return out;
}

std::vector<const HmmDef*> HmmSet::physical_hmms() const {
  auto v = const_cast<HmmSet*>(this)->physical_hmms();
  return {v.begin(), v.end()};
}

int HmmSet::num_physical() const {
  int n = 0;
  for (auto& m : table_)
    if (m->type == 'h') ++n;
  return n;
}

void HmmSet::set_indexes() {
  std::vector<HmmDef*> hmms = physical_hmms();
  std::vector<MacroEntry*> order = table_order();
  // Transition matrices: first use in model scan order.
  std::unordered_set<const TransMat*> seen_t;
  int nt = 0, h = 0;
  for (HmmDef* hmm : hmms) {
    hmm->index = ++h;
    if (hmm->trans && seen_t.insert(hmm->trans.get()).second) hmm->trans->index = ++nt;
  }
  // States and Gaussians: macros first (table order), then the rest in
  // scan order; unused Gaussians (weight <= MINMIX) get no index.
  for (HmmDef* hmm : hmms)
    for (auto& s : hmm->states)
      if (s) {
        s->index = -1;
        for (auto& st : s->streams)
          for (auto& me : st.mix)
            if (me.pdf) me.pdf->index = -1;
      }
  int ns = 0, nm = 0;
  for (MacroEntry* m : order) {
    if (m->type == 's' && m->state->index < 0) m->state->index = ++ns;
    if (m->type == 'm' && m->mix->index < 0) m->mix->index = ++nm;
  }
  for (HmmDef* hmm : hmms)
    for (auto& s : hmm->states)
      if (s && s->index < 0) s->index = ++ns;
  for (HmmDef* hmm : hmms)
    for (auto& s : hmm->states)
      if (s)
        for (auto& st : s->streams)
          for (auto& me : st.mix)
            if (me.pdf && me.pdf->index < 0 && me.weight > MINMIX) me.pdf->index = ++nm;
  // Defunct components left at -1 are reset so callers see "no index".
  for (HmmDef* hmm : hmms)
    for (auto& s : hmm->states)
      if (s)
        for (auto& st : s->streams)
          for (auto& me : st.mix)
            if (me.pdf && me.pdf->index < 0) me.pdf->index = 0;
  num_trans_ = nt;
  num_states_ = ns;
  num_mix_ = nm;
}

const ParamVec* HmmSet::var_floor(int s) const {
  const MacroEntry* m = find_macro('v', "varFloor" + std::to_string(s));
  return m ? m->vec.get() : nullptr;
}

const char* cov_kind_name(CovKind k) {
  static const char* names[] = {"DIAGC", "INVDIAGC", "FULLC", "XFORMC", "LLTC", "NULLC"};
  return names[static_cast<int>(k)];
}

const char* dur_kind_name(DurKind k) {
  static const char* names[] = {"NULLD", "POISSOND", "GAMMAD", "RELD", "GEND"};
  return names[static_cast<int>(k)];
}

void rename_hmm(HmmSet& hs, HmmDef& hmm, const std::string& name) {
  const std::string old = hmm.name;
  for (char type : {'h', 'l'})
    if (MacroEntry* m = hs.find_macro(type, old)) hs.rename_macro(*m, name);
  hmm.name = name;
}

InputXFormPtr HmmSet::find_input_xform(const std::string& name) const {
  for (const InputXFormPtr& x : input_xform_macros)
    if (x->macro == name) return x;
  return nullptr;
}

}  // namespace ghtk
