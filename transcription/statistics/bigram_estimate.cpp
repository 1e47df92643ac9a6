#include "transcription/statistics/bigram_estimate.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "htkio/base/log_math.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

constexpr int kTraceBigram = 4;
constexpr double kLn10 = 2.30258509299404568;

double log2x(double x) { return std::log(x) / std::log(2.0); }
double ent2(double x) { return x > 0.0 ? x * log2x(x) : 0.0; }

// One row of the matrix: the followers' counts scaled to what the floor
// leaves, the others at the floor (a word never followed: uniform).
struct MatrixRow {
  std::vector<float> p;   // by word index
  std::vector<int> kept;  // the followers' counts above the floor (others 0)
  double tot = 0.0;
};

MatrixRow matrix_row(const LabelStats& st, const std::vector<BigramCounts::Follower>& f,
                     float floor) {
  const int n = st.size();
  double tot = 0.0;
  for (const auto& e : f)
    if (e.word != 0) tot += e.count;
  double fsum = static_cast<float>(n - 1) * floor, vsum = 0.0;
  std::vector<int> kept(f.size(), 0);
  for (size_t k = 0; k < f.size(); ++k)
    if (f[k].count / tot > floor && f[k].word != 0) {
      fsum -= floor;
      vsum += f[k].count;
      kept[k] = f[k].count;
    }
  const double scale = (1.0 - fsum) / vsum;
  std::vector<float> row(n + 1);
  for (int j = 1; j <= n; ++j)
    row[j] = j == st.enter() ? 0.0f : tot == 0.0 ? static_cast<float>(1.0 / (n - 1)) : floor;
  for (size_t k = 0; k < f.size(); ++k)
    if (kept[k] > 0) row[f[k].word] = static_cast<float>(kept[k] * scale);
  return {row, kept, tot};
}

std::string matrix_row_text(const std::string& word, const std::vector<float>& row) {
  std::string s = strf("%-8s ", rewrite_string(word, '\\').c_str());
  int rep = 0;
  double x = -1.0;
  for (size_t j = 1; j < row.size(); ++j) {
    // HTK stores ln p in float and writes exp of it back.
    const float l = row[j] < MINLARG ? LZEROF : static_cast<float>(std::log(row[j]));
    const double y = l < LSMALL ? 0.0 : std::exp(static_cast<double>(l));
    if (std::fabs(y - x) <= 0.000001f) {
      ++rep;
      continue;
    }
    if (rep > 0) s += strf("*%d", rep + 1);
    rep = 0;
    x = y;
    s += x == 0.0 ? " 0" : x == 1.0 ? " 1" : strf(" %e", x);
  }
  if (rep > 0) s += strf("*%d", rep + 1);
  return s + "\n";
}

struct RowTrace {
  double ent = 0.0, prob = 0.0;
  int floored = 0, unis = 0, estimated = 0;
};

RowTrace trace_row(const std::vector<BigramCounts::Follower>& f, const MatrixRow& r, int n,
                   float floor) {
  RowTrace t;
  const double fent = ent2(floor);
  if (r.tot == 0.0) {
    t.ent = -log2x(1.0 / (n - 1));
    t.prob = 1.0;
    t.unis = n - 1;
  } else {
    t.ent = -(n - 1) * fent;
    t.prob = floor * (n - 1);
    t.floored = n - 1;
  }
  for (size_t k = 0; k < f.size(); ++k)
    if (r.kept[k] > 0) {
      const float p = r.p[f[k].word];
      t.prob += p - floor;
      t.ent -= ent2(p);
      t.ent += fent;
      --t.floored;
      ++t.estimated;
    }
  return t;
}

}  // namespace

std::string matrix_bigram_text(const LabelStats& st, const BigramOptions& opt, Reporter& rep) {
  const int n = st.size();
  const auto lists = st.bigrams().by_previous(n);
  const bool tr = rep.tracing(kTraceBigram);
  if (tr) rep.print("\n  BIGRAMS from MatBigram\n");
  std::string out;
  double bent = 0.0;
  int tn = 0, tf = 0, tu = 0, tp = 0;
  for (int i = 1; i <= n; ++i) {
    const MatrixRow row = matrix_row(st, lists[i], opt.floor);
    out += matrix_row_text(st.name(i), row.p);
    if (!tr) continue;
    const double tot = row.tot;
    RowTrace t = trace_row(lists[i], row, n, opt.floor);
    if (i != st.exit()) {
      bent += st.count(i) * t.ent;
      tn += st.count(i);
      rep.printf("   %-20s - %4d %s, ent %6.3f [= %6.2f] (P=%7.5f)\n", st.name(i).c_str(),
                 tot == 0.0 ? t.unis : t.estimated, tot == 0.0 ? "unis" : "foll", t.ent,
                 std::pow(2.0, t.ent), t.prob);
    }
    tf += t.floored;
    tu += t.unis;
    tp += t.estimated;
  }
  if (tr) {
    bent /= tn;
    rep.printf("\n  BIGRAM: training data entropy %.3f (perplexity %.2f)\n", bent, std::pow(2.0, bent));
    rep.printf("         Estimated %d, floored %d, unigrammed %d for %d\n", tp, tf, tu, n);
  }
  return out;
}

namespace {

struct BackoffRow {
  std::vector<std::pair<int, float>> probs;  // ln p, by word index
  float bowt = 0.0f;
  double ent = 0.0;
};

// HTK's BuildNEntry: counts above the threshold discounted, the rest of
// the mass to the unigrams of the words not seen after this one.
BackoffRow backoff_row(const LabelStats& st, int i, const std::vector<BigramCounts::Follower>& f,
                       const std::vector<float>& uni, double uent, const BigramOptions& opt) {
  BackoffRow r;
  double tot = 0.0, cnt = 0.0, bsum = 1.0;
  auto kept = [&](const BigramCounts::Follower& e) {
    return e.word != 0 && e.word != st.enter() && e.count > opt.threshold;
  };
  if (i != st.exit())
    for (const auto& e : f) {
      tot += e.count;
      if (kept(e)) {
        cnt += static_cast<float>(e.count - opt.discount);
        bsum -= uni[e.word];
        r.probs.push_back({e.word, 0.0f});
      }
    }
  if (r.probs.empty()) {
    r.ent = uent;
    return r;
  }
  const double bowt = bsum > 0.0 ? (1.0 - cnt / tot) / bsum : 0.0;
  r.ent = bowt > 0.0 ? bowt * (uent - log2x(bowt)) : 0.0;
  size_t k = 0;
  for (const auto& e : f) {
    if (!kept(e)) continue;
    double prob = (static_cast<double>(e.count) - opt.discount) / tot;
    r.probs[k++].second = static_cast<float>(std::log(prob));
    r.ent -= ent2(prob);
    r.ent += ent2(bowt * uni[e.word]);
  }
  r.bowt = bowt > 0.0 ? static_cast<float>(std::log(bowt)) : LZEROF;
  std::sort(r.probs.begin(), r.probs.end());
  return r;
}

std::string arpa_prob(float lnp, float scale) {
  const float p = lnp * scale;
  return p < -99.999 ? strf("%+6.3f", -99.999) : strf("%+6.4f", p);
}

}  // namespace

std::string backoff_bigram_text(const LabelStats& st, const BigramOptions& opt, Reporter& rep) {
  const int n = st.size();
  const bool tr = rep.tracing(kTraceBigram);
  std::vector<float> uni(n + 1, 0.0f);
  int tot = 0;  // HTK sums the (float) counts into an int
  for (int i = 1; i <= n; ++i) {
    uni[i] = i == st.enter() ? 0.0f : st.count(i) < opt.uni_floor ? opt.uni_floor : st.count(i);
    tot = static_cast<int>(static_cast<float>(tot) + uni[i]);
  }
  double uent = 0.0;
  for (int i = 1; i <= n; ++i) {
    uni[i] = uni[i] / static_cast<float>(tot);
    uent -= ent2(uni[i]);
  }
  if (tr) {
    rep.printf("\n  UNIGRAM NEntry        - %4d foll, ent %.3f [= %.3f]\n\n", n, uent, std::pow(2.0, uent));
    rep.print("  BIGRAMS NEntries\n");
  }
  const auto lists = st.bigrams().by_previous(n);
  std::vector<BackoffRow> rows(n + 1);
  int num_bigrams = 0;
  double bent = 0.0;
  for (int i = 1; i <= n; ++i) {
    rows[i] = backoff_row(st, i, lists[i], uni, uent, opt);
    num_bigrams += static_cast<int>(rows[i].probs.size());
    if (tr && i != st.exit()) {
      bent += uni[i == st.enter() ? st.exit() : i] * rows[i].ent;
      rep.printf("   %-20s - %4d foll, ent %6.3f [= %6.2f]\n", st.name(i).c_str(),
                 static_cast<int>(rows[i].probs.size()), rows[i].ent, std::pow(2.0, rows[i].ent));
    }
  }
  if (tr) rep.printf("\n  BIGRAM: training data entropy %.3f (perplexity %.2f)\n", bent, std::pow(2.0, bent));
  const float scale = static_cast<float>(1.0 / kLn10);
  const bool has_bigrams = st.bigrams().num_pairs() > 0;
  std::string s = "\\data\\\n" + strf("ngram 1=%d\n", n);
  if (has_bigrams) s += strf("ngram 2=%d\n", num_bigrams);
  s += "\n\\1-grams:\n";
  for (int i = 1; i <= n; ++i) {
    const float lnp = uni[i] > 0 ? static_cast<float>(std::log(uni[i])) : LZEROF;
    s += arpa_prob(lnp, scale) + "\t" + rewrite_string(st.name(i), '\\');
    if (has_bigrams && !rows[i].probs.empty()) s += strf("\t%+6.4f", rows[i].bowt * scale);
    s += "\n";
  }
  if (has_bigrams) {
    s += "\n\\2-grams:\n";
    for (int i = 1; i <= n; ++i)
      for (const auto& [w, lnp] : rows[i].probs)
        s += arpa_prob(lnp, scale) + "\t" + rewrite_string(st.name(i), '\\') + " " +
             rewrite_string(st.name(w), '\\') + "\n";
  }
  return s + "\n\\end\\\n";
}

}  // namespace ghtk
