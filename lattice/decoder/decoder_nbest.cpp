// The N-best side of the decoder (n_toks > 1), following HTK 3.4.1's HRec:
// every state holds a token set, the best token plus up to n_toks - 1
// others with different word histories, kept relative to the best.
// Merging two sets keeps, per word history (the last real word-end node),
// the best token, and the n_toks best overall (TokSetMerge). A word end
// records its best token as the path and the others as alternatives, which
// become the arcs of the word lattice at the end of the utterance.
#include <algorithm>

#include "htkio/base/log_math.h"
#include "lattice/decoder/decoder.h"

namespace ghtk {

void Decoder::init_sets(int node) {
  rel_of_[node] = rel_pool_.take(static_cast<size_t>(nslots_[node]) * ntok_);
  int* n = nrels(node);
  RelTok* r = rels(node);
  for (int k = 0; k < nslots_[node]; ++k) {
    n[k] = 1;
    r[k * ntok_] = rel_max();
  }
}

// cmp (with the relative tokens of its set) merged into res. When equal,
// the new token wins, as in HTK, so that propagation done again replaces
// paths.
void Decoder::merge(Tok& res, int& res_n, RelTok* res_set, const Tok& cmp, int src_n,
                    const RelTok* src_set) {
  Tok other;
  int other_n;
  const RelTok* other_set;
  if (cmp.like >= res.like) {
    if (!(cmp.like > nthresh_)) return;
    if (!(res.like > nthresh_)) {
      res = cmp;
      std::copy(src_set, src_set + src_n, res_set);
      res_n = src_n;
      return;
    }
    other = res;
    std::copy(res_set, res_set + res_n, merge_tmp_.data());
    other_set = merge_tmp_.data();
    other_n = res_n;
    res = cmp;
    std::copy(src_set, src_set + src_n, res_set);
    res_n = src_n;
  } else {
    if (!(cmp.like > nthresh_)) return;
    other = cmp;
    other_set = src_set;
    other_n = src_n;
  }
  const float diff = static_cast<float>(res.like - other.like);
  // The histories res had before the merge: HTK looks a token's history up
  // there (its last place, HTK's node->aux) and searches on from it.
  const int n0 = res_n;
  int* before = merge_words_.data();
  for (int i = 0; i < n0; ++i) before[i] = res_set[i].word;
  const float limit = static_cast<float>(nthresh_ - other.like);
  for (int i = 0; i < other_n; ++i) {
    const RelTok& cur = other_set[i];
    if (cur.like < limit) break;
    const int w = cur.word;
    int aux = 0;
    for (int k = n0 - 1; k >= 0; --k)
      if (before[k] == w) {
        aux = k + 1;
        break;
      }
    const float like = cur.like - diff;
    RelTok* mch = nullptr;
    // The token with the same history, if it is still in the set.
    if (aux != 0)
      for (int k = aux - 1; k < res_n; ++k)
        if (res_set[k].word == w) {
          mch = res_set + k;
          break;
        }
    if (!mch) {
      if (res_n < ntok_) {
        mch = res_set + res_n++;
        *mch = rel_null();
      } else {
        mch = res_set + res_n - 1;
      }
    }
    if (like > mch->like) {
      // Insertion in likelihood order; res_set[0] (relative 0) stays first.
      for (--mch; like > mch->like; --mch) mch[1] = mch[0];
      ++mch;
      *mch = RelTok{like, cur.lm, cur.path, cur.align, cur.word};
    }
  }
}

// A new state or model alignment record for every token of a set, all
// scored with the best token (as HTK).
void Decoder::align_all(int node, int state, double like, int frame, Tok& tok, int n,
                        RelTok* set) {
  auto needs = [&](int a) {
    return state < 0 || a < 0 || aligns_[a].state != state || aligns_[a].node != node;
  };
  if (needs(tok.align)) {
    tok.align = new_align(node, state, like, frame, tok.align);
    set[0].align = tok.align;
  }
  for (int k = 1; k < n; ++k)
    if (needs(set[k].align)) set[k].align = new_align(node, state, like, frame, set[k].align);
}

// The token set reaching slot j from its predecessors: the set of the
// first, merged with each of the others, each through its transition.
void Decoder::gather_n(const DecoderHmm& h, int node, int j, Tok& res, int& res_n,
                       RelTok* res_set) {
  const Tok* s = toks(node);
  const int* sn = nrels(node);
  const RelTok* ss = rels(node);
  int i = h.lo[j];
  res = s[i];
  res_n = sn[i];
  std::copy(ss + i * ntok_, ss + i * ntok_ + res_n, res_set);
  res.like += h.t(i, j);
  for (++i; i <= h.hi[j]; ++i) {
    Tok cmp = s[i];
    cmp.like += h.t(i, j);
    merge(res, res_n, res_set, cmp, sn[i], ss + i * ntok_);
  }
}

void Decoder::step_hmm1_n(int node) {
  const DecoderHmm& h = *hmm_of_[node];
  const int N = h.n, K = ntok_;
  Tok* s = toks(node);
  int* sn = nrels(node);
  RelTok* ss = rels(node);
  Tok max = null_tok();
  for (int j = 1; j < N - 1; ++j) {
    Tok& res = buf_[j];
    int& rn = buf_n_[j];
    RelTok* rs = buf_rel_.data() + j * K;
    gather_n(h, node, j, res, rn, rs);
    if (res.like > gen_thresh_) {
      const float o = outp(h.state[j], obs_);
      res.like += o;
      if (res.like > max.like) max = res;
      if (opt_.states)
        align_all(node, j + 1, res.like - o - res.lm * scale_, frame_ - 1, res, rn, rs);
    } else {
      res = null_tok();
      rn = 1;
    }
  }
  // The entry state is empty again; the new tokens replace the old.
  buf_[0] = null_tok();
  buf_n_[0] = 1;
  buf_rel_[0] = rel_max();
  for (int k = 0; k < N - 1; ++k) {
    s[k] = buf_[k];
    sn[k] = buf_n_[k];
    std::copy(buf_rel_.data() + k * K, buf_rel_.data() + k * K + sn[k], ss + k * K);
  }
  if (max.like > gen_max_.like) gen_max_ = max;
  max_[node] = static_cast<float>(max.like);

  const int X = N - 1;
  Tok& ex = s[X];
  int& xn = sn[X];
  RelTok* xs = ss + X * K;
  gather_n(h, node, X, ex, xn, xs);
  if (ex.like > LSMALLF) {
    const double to_word = ex.like + word_end_like_[node];
    if (to_word > word_max_.like) word_max_.like = to_word;
    if (!info_[node].tr0 && opt_.models)
      align_all(node, -1, ex.like - ex.lm * scale_, frame_, ex, xn, xs);
  } else {
    ex = null_tok();
    xn = 1;
  }
}

void Decoder::step_hmm2_n(int node) {
  const DecoderHmm& h = *hmm_of_[node];
  const int X = h.n - 1;
  Tok* s = toks(node);
  int* sn = nrels(node);
  RelTok* ss = rels(node);
  Tok cmp = s[0];
  cmp.like += h.t(0, X);
  merge(s[X], sn[X], ss + X * ntok_, cmp, sn[0], ss);
  if (opt_.models && s[X].like > LSMALLF)
    align_all(node, -1, s[X].like - s[X].lm * scale_, frame_, s[X], sn[X], ss + X * ntok_);
}

void Decoder::step_word1_n(int node) {
  Tok* s = toks(node);
  int* sn = nrels(node);
  s[0] = s[1] = null_tok();
  sn[0] = sn[1] = 1;
  max_[node] = LZEROF;
}

// A word end: the best token's history gets a new path record, the other
// tokens of the set become its alternatives; one token leaves.
void Decoder::step_word2_n(int node) {
  const NodeInfo& nd = info_[node];
  Tok* s = toks(node);
  int* sn = nrels(node);
  RelTok* ss = rels(node);
  if (!nd.path) {
    s[1] = s[0];
    sn[1] = sn[0];
    std::copy(ss, ss + sn[0], ss + ntok_);
    return;
  }
  Tok& ex = s[1];
  ex = s[0];
  if (nd.pron) {
    ex.like += wordpen_;
    ex.like += nd.pron_like;
  }
  const int depth = s[0].path >= 0 ? paths_[s[0].path].depth + 1 : 0;
  paths_.push_back(PathRec{s[0].path, node, frame_, ex.align, depth, ex.lm, ex.like});
  const int pid = static_cast<int>(paths_.size()) - 1;
  ex.path = pid;
  ex.lm = 0.0f;
  ex.align = -1;
  sn[1] = 1;
  ss[ntok_] = RelTok{0.0f, 0.0f, pid, -1, nd.pron ? node : ss[0].word};
  int last = -1;
  for (int i = 1; i < sn[0]; ++i) {
    const RelTok& cur = ss[i];
    alts_.push_back(AltRec{cur.path, paths_[pid].like + cur.like, cur.lm, cur.align, -1});
    const int x = static_cast<int>(alts_.size()) - 1;
    (last < 0 ? paths_[pid].alt : alts_[last].next) = x;
    last = x;
  }
}

void Decoder::enter_n(int node, const Tok& src, int src_n, const RelTok* src_set) {
  if (!active_[node]) attach(node);
  Tok& res = toks(node)[0];
  merge(res, nrels(node)[0], rels(node), src, src_n, src_set);
  if (res.like > max_[node]) max_[node] = static_cast<float>(res.like);
}

void Decoder::step2_n(int node) {
  const NodeInfo& nd = info_[node];
  if (!nd.hmm)
    step_word2_n(node);
  else if (nd.tr0)
    step_hmm2_n(node);
  const int X = exit_slot(node);
  Tok tok = toks(node)[X];
  if (!nd.hmm && tok.like < word_thresh_) tok = null_tok();
  if (!(tok.like > gen_thresh_)) return;
  const int xn = nrels(node)[X];
  const RelTok* xs = rels(node) + X * ntok_;
  RelTok* pass = pass_tmp_.data();
  std::copy(xs, xs + xn, pass);
  const NetLink* l = net_.links.data() + nd.first_link;
  for (int i = 0; i < nd.num_links; ++i) {
    Tok x = tok;
    x.like = tok.like + l[i].like * scale_;
    x.lm = tok.lm + l[i].like;
    for (int k = 0; k < xn; ++k) pass[k].lm = xs[k].lm + l[i].like;
    if (x.like > gen_thresh_) enter_n(l[i].node, x, xn, pass);
  }
}

}  // namespace ghtk
