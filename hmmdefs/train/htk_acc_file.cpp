#include "hmmdefs/train/htk_acc_file.h"

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <type_traits>
#include <vector>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

constexpr int kMarker = 123456;

// The accumulator blocks HTK dumps, in its scan order: for each model the
// blocks of the structures it meets first. A block is written as HTK holds
// it: the sums (from offset sums, count values), then the occupation(s).
struct Dump {
  struct Block {
    size_t sums, n_sums;  // values written first
    size_t occ, n_occ;    // then the occupation(s)
  };
  struct Model {
    int flat;
    std::vector<Block> blocks;
  };
  std::vector<Model> models;
};

Dump dump_plan(const fb::FlatSet& set, const AccLayout& l, const HtkAccFormat& f) {
  std::vector<char> state_seen(set.states.size(), 0), gauss_seen(set.n_gauss(), 0),
      mean_seen(set.mean_vecs.size(), 0), var_seen(set.var_vecs.size(), 0),
      trans_seen(set.trans.size(), 0);
  Dump d;
  for (int m = 0; m < static_cast<int>(set.models.size()); ++m) {
    const fb::FlatModel& fm = set.models[m];
    Dump::Model dm{m, {}};
    for (int s : fm.states) {
      if (state_seen[s]) continue;
      state_seen[s] = 1;
      for (int k = 0; k < set.n_streams(); ++k) {
        const int sk = set.states[s].first_stream + k;
        const fb::FlatStream& st = set.streams[sk];
        const size_t so = l.stream_off[sk];
        dm.blocks.push_back({so + 1, static_cast<size_t>(st.n_comp), so, 1});
        for (int c = st.first_comp; c < st.first_comp + st.n_comp; ++c) {
          const int g = set.comps[c].gauss;
          if (gauss_seen[g]) continue;
          gauss_seen[g] = 1;
          const int mv = set.gauss_mean[g], vv = set.gauss_var[g];
          if (f.means && !mean_seen[mv]) {
            mean_seen[mv] = 1;
            const size_t n = set.mean_vecs[mv].size();
            dm.blocks.push_back({l.mean_off[mv] + 1, n, l.mean_off[mv], 1});
          }
          if (f.vars && !var_seen[vv]) {
            var_seen[vv] = 1;
            const size_t n = set.var_vecs[vv].size();
            dm.blocks.push_back({l.var_off[vv] + 1, n, l.var_off[vv], 1});
          }
        }
      }
    }
    if (!trans_seen[fm.trans]) {
      trans_seen[fm.trans] = 1;
      const size_t n = set.trans[fm.trans].n, to = l.trans_off[fm.trans];
      dm.blocks.push_back({to + n, n * n, to, n});
    }
    d.models.push_back(std::move(dm));
  }
  return d;
}

class Writer {
 public:
  explicit Writer(const HtkAccFormat& f) : f_(f) {}
  void name(const std::string& s) { out_ += rewrite_string(s, '"') + "\n"; }
  // HTK's WriteInt / WriteFloat: " %d" / " %e" text, or the 4 bytes.
  void integer(int32_t v, bool binary) {
    if (binary)
      word(bits(v));
    else
      out_ += strf(" %d", v);
  }
  void real(float v, bool binary) {
    if (binary)
      word(bits(v));
    else
      out_ += strf(" %e", v);
  }
  void newline() {
    if (!f_.binary) out_ += '\n';
  }
  std::string take() { return std::move(out_); }

 private:
  template <class T>
  static uint32_t bits(T v) {
    static_assert(sizeof(T) == 4, "HTK writes 4-byte numbers");
    uint32_t u;
    std::memcpy(&u, &v, 4);
    return u;
  }
  void word(uint32_t u) {
    for (int i = 0; i < 4; ++i) {
      const int shift = f_.natural_write ? 8 * i : 8 * (3 - i);
      out_ += static_cast<char>((u >> shift) & 0xff);
    }
  }
  const HtkAccFormat& f_;
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& data, const std::string& path, const HtkAccFormat& f)
      : d_(data), path_(path), f_(f) {}
  std::string name() {
    skip_space();
    if (pos_ >= d_.size() || d_[pos_] != '"') fail("model name expected");
    std::string s;
    for (++pos_;; ++pos_) {
      if (pos_ >= d_.size()) fail("unterminated model name");
      char c = d_[pos_];
      if (c == '"') break;
      if (c == '\\' && pos_ + 1 < d_.size()) {
        c = d_[++pos_];
        if (c >= '0' && c <= '7' && pos_ + 2 < d_.size()) {
          c = static_cast<char>((c - '0') * 64 + (d_[pos_ + 1] - '0') * 8 + (d_[pos_ + 2] - '0'));
          pos_ += 2;
        }
      }
      s += c;
    }
    ++pos_;
    if (pos_ >= d_.size() || d_[pos_] != '\n')
      raise(7150, strf("CheckPName: Cant find EOL in %s", path_.c_str()));
    ++pos_;
    return s;
  }
  int32_t integer(bool binary) { return get<int32_t>(binary); }
  float real(bool binary) { return get<float>(binary); }
  void skip_newline() {
    if (pos_ < d_.size() && d_[pos_] == '\n') ++pos_;
  }
  void expect_end() {
    skip_space();
    if (pos_ != d_.size()) fail("unexpected data after the totals");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    raise(7350, strf("LoadAccs: %s: %s at byte %zu", path_.c_str(), what.c_str(), pos_));
  }
  template <class T>
  T get(bool binary) {
    if (!binary) return static_cast<T>(number(std::is_integral_v<T>));
    const uint32_t u = word();
    T v;
    std::memcpy(&v, &u, 4);
    return v;
  }
  void skip_space() {
    while (pos_ < d_.size() && std::isspace(static_cast<unsigned char>(d_[pos_]))) ++pos_;
  }
  uint32_t word() {
    if (pos_ + 4 > d_.size()) fail("file is truncated");
    uint32_t u = 0;
    for (int i = 0; i < 4; ++i) {
      const uint32_t b = static_cast<unsigned char>(d_[pos_ + i]);
      u |= b << (f_.natural_read ? 8 * i : 8 * (3 - i));
    }
    pos_ += 4;
    return u;
  }
  double number(bool integral) {
    skip_space();
    const char* start = d_.c_str() + pos_;
    char* end = nullptr;
    const double v = integral ? static_cast<double>(std::strtol(start, &end, 10)) : std::strtod(start, &end);
    if (end == start) fail(integral ? "integer expected" : "number expected");
    pos_ += static_cast<size_t>(end - start);
    return v;
  }
  const std::string& d_;
  std::string path_;
  const HtkAccFormat& f_;
  size_t pos_ = 0;
};

}  // namespace

bool looks_like_htk_accs(const std::string& data) {
  size_t i = 0;
  while (i < data.size() && std::isspace(static_cast<unsigned char>(data[i]))) ++i;
  return i < data.size() && data[i] == '"';
}

std::string format_htk_accs(const fb::FlatSet& set, const AccLayout& layout,
                            const AccTotals& totals, const HtkAccFormat& f) {
  Writer w(f);
  for (const Dump::Model& m : dump_plan(set, layout, f).models) {
    w.name(set.models[m.flat].name);
    w.integer(static_cast<int32_t>(totals.examples(m.flat)), f.binary);
    for (const Dump::Block& b : m.blocks) {
      const bool matrix = b.n_occ > 1;  // a transition matrix: one row a line
      const size_t row = matrix ? b.n_occ : b.n_sums;
      for (size_t i = 0; i < b.n_sums; ++i) {
        w.real(static_cast<float>(totals.value(b.sums + i)), f.binary);
        if ((i + 1) % row == 0) w.newline();
      }
      for (size_t i = 0; i < b.n_occ; ++i)
        w.real(static_cast<float>(totals.value(b.occ + i)), f.binary);
      if (matrix) w.newline();
      w.newline();
    }
    w.integer(kMarker, f.binary);
    w.newline();
  }
  w.real(static_cast<float>(totals.log_prob()), f.totals_binary);
  w.integer(static_cast<int32_t>(totals.frames()), f.totals_binary);
  return w.take();
}

AccTotals parse_htk_accs(const std::string& data, const std::string& path, const fb::FlatSet& set,
                         const AccLayout& layout, const HtkAccFormat& f) {
  Reader r(data, path, f);
  std::vector<double> values(layout.size, 0.0);
  std::vector<int64_t> examples(set.models.size(), 0);
  for (const Dump::Model& m : dump_plan(set, layout, f).models) {
    const std::string& want = set.models[m.flat].name;
    const std::string got = r.name();
    if (got != want)
      raise(7150, strf("CheckPName: expected %s got %s in %s", want.c_str(), got.c_str(), path.c_str()));
    examples[m.flat] = r.integer(f.binary);
    for (const Dump::Block& b : m.blocks) {
      for (size_t i = 0; i < b.n_sums; ++i) values[b.sums + i] = r.real(f.binary);
      for (size_t i = 0; i < b.n_occ; ++i) values[b.occ + i] = r.real(f.binary);
    }
    if (r.integer(f.binary) != kMarker)
      raise(7150, strf("CheckMarker: Marker Expected in Dump File %s", path.c_str()));
  }
  // A text body ends its last line; binary totals follow that newline.
  // (HTK itself reads the totals from the newline on, a byte early.)
  if (!f.binary && f.totals_binary) r.skip_newline();
  const double log_prob = r.real(f.totals_binary);
  const int64_t frames = r.integer(f.totals_binary);
  r.expect_end();
  return AccTotals::from_values(values, examples, log_prob, frames);
}

}  // namespace ghtk
