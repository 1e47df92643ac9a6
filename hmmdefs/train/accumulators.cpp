#include "hmmdefs/train/accumulators.h"

#include <cmath>
#include <cstring>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

constexpr int kFracBits = 56;               // fixed point: value * 2^56
constexpr double kMaxAbs = 1.0e18;          // |value| of one utterance's statistic
const char kMagic[8] = {'G', 'H', 'T', 'K', 'A', 'C', 'C', '1'};

__int128 to_fixed(double d) {
  if (!(std::fabs(d) < kMaxAbs))
    raise(7399, strf("AccTotals: statistic %g too large (or not a number) to accumulate", d));
  // d * 2^56 = a * 2^62 + r with a = trunc(d * 2^-6) and r exact in
  // double; r is truncated to an integer. Plain 64-bit conversions only
  // (a direct double -> int128 conversion is a slow library call). Any
  // fixed rounding rule gives exact, order-free sums; the truncation is
  // below 2^-56.
  const double x = d * 0x1p-6;
  const int64_t a = static_cast<int64_t>(x);
  const double r = (x - static_cast<double>(a)) * 0x1p62;
  // a * 2^62 as a product: shifting a negative value left is undefined.
  return static_cast<__int128>(a) * (static_cast<__int128>(1) << 62) + static_cast<int64_t>(r);
}

double from_fixed(__int128 v) { return std::ldexp(static_cast<double>(v), -kFracBits); }

// FNV-1a over bytes.
struct Hasher {
  uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, size_t n) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  }
  template <class T> void pod(const T& v) { bytes(&v, sizeof v); }
};

}  // namespace

AccLayout AccLayout::build(fb::FlatSet& set) {
  AccLayout l;
  l.dim = set.dim;
  auto add = [&](size_t len) {
    l.block_off.push_back(l.size);
    l.block_len.push_back(len);
    l.size += len;
    return l.block_off.back();
  };
  for (size_t t = 0; t < set.trans.size(); ++t) {
    const size_t n = set.trans[t].n;
    set.trans[t].acc = static_cast<int>(l.block_off.size());
    l.trans_off.push_back(add(n + n * n));
  }
  for (fb::FlatStream& st : set.streams) {
    st.acc = static_cast<int>(l.block_off.size());
    l.stream_off.push_back(add(1 + st.n_comp));
  }
  for (const fb::FlatVec& v : set.mean_vecs) l.mean_off.push_back(add(1 + v.size()));
  for (const fb::FlatVec& v : set.var_vecs) l.var_off.push_back(add(1 + v.size()));
  return l;
}

UttAccum::UttAccum(const AccLayout& layout)
    : layout_(&layout), val_(layout.size, 0.0), stamp_(layout.block_off.size(), 0) {}

void UttAccum::clear() {
  ++gen_;
  touched_.clear();
  example_models_.clear();
  log_prob = 0.0;
  jacobian = 0.0;
  frames = 0;
}

AccTotals::AccTotals(const AccLayout& layout, size_t n_models)
    : val_(layout.size, 0), examples_(n_models, 0) {}

void AccTotals::add(const UttAccum& u) {
  const AccLayout& l = *u.layout_;
  for (int b : u.touched_) {
    const size_t off = l.block_off[b];
    for (size_t i = 0; i < l.block_len[b]; ++i)
      if (u.val_[off + i] != 0.0) val_[off + i] += to_fixed(u.val_[off + i]);
  }
  for (int m : u.example_models_) examples_[m] += 1;
  log_prob_ += to_fixed(u.log_prob);
  log_prob_ += to_fixed(u.jacobian);
  frames_ += u.frames;
  ++utterances_;
}

void AccTotals::add(const AccTotals& o) {
  if (o.val_.size() != val_.size() || o.examples_.size() != examples_.size())
    raise(7351, "AccTotals: accumulators of different model sets cannot be added");
  for (size_t i = 0; i < val_.size(); ++i) val_[i] += o.val_[i];
  for (size_t i = 0; i < examples_.size(); ++i) examples_[i] += o.examples_[i];
  log_prob_ += o.log_prob_;
  frames_ += o.frames_;
  utterances_ += o.utterances_;
}

AccTotals AccTotals::from_values(const std::vector<double>& values,
                                 const std::vector<int64_t>& examples, double log_prob,
                                 int64_t frames) {
  AccTotals a;
  a.val_.reserve(values.size());
  for (double v : values) a.val_.push_back(to_fixed(v));
  a.examples_ = examples;
  a.log_prob_ = to_fixed(log_prob);
  a.frames_ = frames;
  return a;
}

double AccTotals::value(size_t i) const { return from_fixed(val_[i]); }
double AccTotals::log_prob() const { return from_fixed(log_prob_); }

uint64_t set_fingerprint(const fb::FlatSet& set, const AccLayout& layout) {
  Hasher h;
  h.pod(set.dim);
  h.pod(layout.size);
  for (const auto& m : set.models) {
    h.bytes(m.name.data(), m.name.size());
    h.pod(m.n_states);
    h.pod(m.trans);
    for (int s : m.states) h.pod(s);
  }
  // Parameter values too: mean and variance statistics are sums around
  // the current means, so they only make sense for the very same models.
  for (const auto& t : set.trans) h.bytes(t.log_a.data(), t.log_a.size() * sizeof(double));
  for (const auto& c : set.comps) h.pod(c.weight);
  h.bytes(set.mean.data(), set.mean.size() * sizeof(double));
  h.bytes(set.gconst.data(), set.gconst.size() * sizeof(float));
  for (int w : set.swidth) h.pod(w);
  return h.h;
}

std::string AccTotals::format(uint64_t fingerprint) const {
  std::string out(kMagic, sizeof kMagic);
  auto put = [&](const void* p, size_t n) { out.append(static_cast<const char*>(p), n); };
  const uint64_t n_val = val_.size(), n_models = examples_.size();
  put(&fingerprint, 8);
  put(&n_val, 8);
  put(&n_models, 8);
  put(&log_prob_, sizeof log_prob_);
  put(&frames_, 8);
  put(&utterances_, 8);
  put(examples_.data(), examples_.size() * 8);
  put(val_.data(), val_.size() * sizeof(__int128));
  return out;
}

AccTotals AccTotals::parse(const std::string& data, const std::string& path, uint64_t fingerprint,
                           size_t size, size_t n_models) {
  size_t pos = 0;
  auto get = [&](void* p, size_t n) {
    if (pos + n > data.size())
      raise(7350, strf("LoadAccs: accumulator file %s is truncated", path.c_str()));
    std::memcpy(p, data.data() + pos, n);
    pos += n;
  };
  char magic[8];
  get(magic, 8);
  if (std::memcmp(magic, kMagic, 8) != 0)
    raise(7350, strf("LoadAccs: %s is not an accumulator file written by HERest -p", path.c_str()));
  uint64_t fp = 0, n_val = 0, n_mod = 0;
  get(&fp, 8);
  get(&n_val, 8);
  get(&n_mod, 8);
  if (fp != fingerprint || n_val != size || n_mod != n_models)
    raise(7351, strf("LoadAccs: accumulator file %s was made with another model set "
                     "(models, structure or parameters differ from the loaded ones)",
                     path.c_str()));
  AccTotals a;
  a.val_.resize(size);
  a.examples_.resize(n_models);
  get(&a.log_prob_, sizeof a.log_prob_);
  get(&a.frames_, 8);
  get(&a.utterances_, 8);
  get(a.examples_.data(), n_models * 8);
  get(a.val_.data(), size * sizeof(__int128));
  if (pos != data.size())
    raise(7350, strf("LoadAccs: accumulator file %s has trailing data", path.c_str()));
  return a;
}

}  // namespace ghtk
