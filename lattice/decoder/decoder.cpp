#include "lattice/decoder/decoder.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "htkio/base/error.h"
#include "htkio/base/log_math.h"

namespace ghtk {

Decoder::Decoder(const Network& net, const DecoderModels& models, const DecoderOptions& opt)
    : net_(net), models_(models), opt_(opt) {
  gc_threshold_ = opt.gc_records;
  scale_ = static_cast<float>(opt.lm_scale);
  wordpen_ = static_cast<float>(opt.word_pen);
  pscale_ = static_cast<float>(opt.pr_scale);
  const int n = net.num_nodes();
  tok_base_.resize(n);
  nslots_.resize(n);
  int total = 0, maxn = 2;
  for (int i = 0; i < n; ++i) {
    const NetNode& nd = net.nodes[i];
    nslots_[i] = nd.kind == NetNode::Hmm ? models.hmm(nd.hmm).n : 2;
    maxn = std::max(maxn, nslots_[i]);
    tok_base_[i] = total;
    total += nslots_[i];
  }
  tok_.assign(total, null_tok());
  info_.resize(n);
  for (int i = 0; i < n; ++i) {
    const NetNode& nd = net.nodes[i];
    info_[i] = NodeInfo{nd.first_link, nd.num_links, nd.kind == NetNode::Hmm, nd.tr0,
                        nd.kind == NetNode::Word && (nd.pron || !nd.tag.empty()),
                        nd.pron != nullptr, (nd.pron ? nd.pron->log_prob() : 0.0f) * pscale_};
  }
  hmm_of_.assign(n, nullptr);
  for (int i = 0; i < n; ++i)
    if (net.nodes[i].kind == NetNode::Hmm) hmm_of_[i] = &models.hmm(net.nodes[i].hmm);
  head_ = n;
  tail_ = n + 1;
  next_.assign(n + 2, -1);
  prev_.assign(n + 2, -1);
  active_.assign(n, 0);
  out_of_order_.assign(n, 0);
  max_.assign(n, LZEROF);
  word_end_like_.assign(n, LZEROF);
  buf_.assign(maxn, null_tok());
  cache_ = models.make_cache();
  active_scores_.reserve(n);
  if (opt.n_toks > 1) {
    ntok_ = opt.n_toks;
    nrel_.assign(total, 1);
    rel_of_.assign(n, nullptr);
    buf_n_.assign(maxn, 1);
    buf_rel_.assign(static_cast<size_t>(maxn) * ntok_, rel_max());
    merge_tmp_.resize(ntok_);
    pass_tmp_.resize(ntok_);
    merge_words_.resize(ntok_);
  }
}

float Decoder::outp(int state, const float* frame) {
  return models_.state_log_prob(state, frame, frame_, cache_);
}

// ---- the instance list (HTK keeps it in token propagation order) ----

void Decoder::attach(int node) {
  Tok* t = toks(node);
  for (int k = 0; k < nslots_[node]; ++k) t[k] = null_tok();
  if (ntok_) init_sets(node);
  max_[node] = LZEROF;
  next_[node] = tail_;
  prev_[node] = prev_[tail_];
  next_[prev_[tail_]] = node;
  prev_[tail_] = node;
  active_[node] = 1;
  word_end_like_[node] = net_.nodes[node].wd0 ? like_to_word(node) : LZEROF;
  ++num_active_;
  out_of_order_[node] = 1;
  reorder(node);
}

void Decoder::detach(int node) {
  if (ntok_) rel_pool_.give(rel_of_[node], static_cast<size_t>(nslots_[node]) * ntok_);
  next_[prev_[node]] = next_[node];
  prev_[next_[node]] = prev_[node];
  active_[node] = 0;
  --num_active_;
}

void Decoder::move_to_recent(int node, int started_by) {
  // A loop of nodes crossed in no time (!NULL words, tee models) would move
  // the node that started the moves: HTK's SANITY check.
  if (node == started_by) raise(8521, "MoveToRecent: Loop resulted in circular move");
  // The instance that picks the next one to step may move: step from its
  // predecessor instead.
  if (node == pass_next_) pass_next_ = prev_[node];
  next_[prev_[node]] = next_[node];
  prev_[next_[node]] = prev_[node];
  next_[node] = tail_;
  prev_[node] = prev_[tail_];
  next_[prev_[tail_]] = node;
  prev_[tail_] = node;
  out_of_order_[node] = 1;
}

// Nodes reached within the frame (word ends, tee models) must come after
// the node that feeds them: HTK's ReOrderList, depth first, with a stack
// in place of its recursion so that long chains cannot overflow the
// native stack (the visiting order is the recursion's).
void Decoder::reorder(int start) {
  std::vector<int>& stack = reorder_stack_;
  stack.assign(1, start);
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    if (!active_[node] || !out_of_order_[node]) continue;
    out_of_order_[node] = 0;
    const NetNode& nd = net_.nodes[node];
    const NetLink* l = net_.links_of(nd);
    int n = 0;
    while (n < nd.num_links && net_.nodes[l[n].node].tr0) ++n;
    for (int i = 0; i < n; ++i)
      if (active_[l[i].node]) move_to_recent(l[i].node, start);
    for (int i = n - 1; i >= 0; --i) stack.push_back(l[i].node);
  }
}

// Best LM score from an HMM exit to a word end within the frame.
float Decoder::like_to_word(int node) const {
  float best = LZEROF;
  const NetNode& nd = net_.nodes[node];
  const NetLink* l = net_.links_of(nd);
  for (int i = 0; i < nd.num_links; ++i) {
    const NetNode& dest = net_.nodes[l[i].node];
    if (!dest.tr0) break;
    float like = l[i].like * scale_;
    if (like <= best) continue;
    if (dest.kind == NetNode::Word) {
      best = like;
    } else if (dest.wd0) {
      const DecoderHmm& h = models_.hmm(dest.hmm);
      like += h.t(0, h.n - 1);
      like += like_to_word(l[i].node);
      if (like > best) best = like;
    }
  }
  return best;
}

int Decoder::new_align(int node, int state, double like, int frame, int prev) {
  aligns_.push_back(AlignRec{prev, node, state, frame, like});
  return static_cast<int>(aligns_.size()) - 1;
}

// ---- the two passes ----

void Decoder::step_hmm1(int node) {
  const DecoderHmm& h = *hmm_of_[node];
  const int N = h.n;
  Tok* s = toks(node);
  Tok max = null_tok();
  // Every state reads the tokens of the previous frame. When no state has
  // a predecessor after it (left-to-right models) updating from the last
  // state down keeps those intact without a copy; otherwise go through buf_.
  Tok* dst = h.forward_only ? s : buf_.data();
  for (int jj = 1; jj < N - 1; ++jj) {
    const int j = h.forward_only ? N - 1 - jj : jj;
    int i = h.lo[j];
    Tok res = s[i];
    res.like += h.t(i, j);
    for (++i; i <= h.hi[j]; ++i) {
      double like = s[i].like + h.t(i, j);
      if (like > res.like) {
        res = s[i];
        res.like = like;
      }
    }
    if (res.like > gen_thresh_) {
      float o = outp(h.state[j], obs_);
      res.like += o;
      if (res.like > max.like) max = res;
      if (opt_.states &&
          (res.align < 0 || aligns_[res.align].state != j + 1 || aligns_[res.align].node != node))
        res.align = new_align(node, j + 1, res.like - o - res.lm * scale_, frame_ - 1, res.align);
    } else {
      res = null_tok();
    }
    dst[j] = res;
  }
  s[0] = null_tok();  // entry tokens are valid for one frame only
  if (!h.forward_only)
    for (int j = 1; j < N - 1; ++j) s[j] = buf_[j];
  if (max.like > gen_max_.like) gen_max_ = max;
  max_[node] = static_cast<float>(max.like);

  Tok& ex = s[N - 1];
  int i = h.lo[N - 1];
  ex = s[i];
  ex.like += h.t(i, N - 1);
  for (++i; i <= h.hi[N - 1]; ++i) {
    double like = s[i].like + h.t(i, N - 1);
    if (like > ex.like) {
      ex = s[i];
      ex.like = like;
    }
  }
  if (ex.like > LSMALLF) {
    double to_word = ex.like + word_end_like_[node];
    if (to_word > word_max_.like) word_max_.like = to_word;
    if (!info_[node].tr0 && opt_.models)
      ex.align = new_align(node, -1, ex.like - ex.lm * scale_, frame_, ex.align);
  } else {
    ex = null_tok();
  }
}

// A tee model's entry token reaches its exit in the same frame.
void Decoder::step_hmm2(int node) {
  const DecoderHmm& h = *hmm_of_[node];
  Tok* s = toks(node);
  Tok& ex = s[h.n - 1];
  double like = s[0].like + h.t(0, h.n - 1);
  if (like > ex.like) {
    ex = s[0];
    ex.like = like;
  }
  if (opt_.models && ex.like > LSMALLF)
    ex.align = new_align(node, -1, ex.like - ex.lm * scale_, frame_, ex.align);
}

void Decoder::step_word1(int node) {
  Tok* s = toks(node);
  s[0] = s[1] = null_tok();
  max_[node] = LZEROF;
}

void Decoder::step_word2(int node) {
  const NodeInfo& nd = info_[node];
  Tok* s = toks(node);
  s[1] = s[0];
  if (!nd.path) return;
  Tok& ex = s[1];
  if (nd.pron) {
    ex.like += wordpen_;
    ex.like += nd.pron_like;
  }
  int depth = s[0].path >= 0 ? paths_[s[0].path].depth + 1 : 0;
  paths_.push_back(PathRec{s[0].path, node, frame_, ex.align, depth, ex.lm, ex.like});
  ex.path = static_cast<int>(paths_.size()) - 1;
  ex.lm = 0.0f;
  ex.align = -1;
}

void Decoder::enter(int node, const Tok& src) {
  if (!active_[node]) attach(node);
  Tok& res = toks(node)[0];
  if (src.like > res.like) res = src;
  if (res.like > max_[node]) max_[node] = static_cast<float>(res.like);
}

void Decoder::step2(int node) {
  if (ntok_) return step2_n(node);
  const NodeInfo& nd = info_[node];
  if (!nd.hmm)
    step_word2(node);
  else if (nd.tr0)
    step_hmm2(node);
  Tok tok = toks(node)[exit_slot(node)];
  if (!nd.hmm && tok.like < word_thresh_) tok = null_tok();
  if (!(tok.like > gen_thresh_)) return;
  const NetLink* l = net_.links.data() + nd.first_link;
  for (int i = 0; i < nd.num_links; ++i) {
    Tok x = tok;
    x.like = tok.like + l[i].like * scale_;
    x.lm = tok.lm + l[i].like;
    if (x.like > gen_thresh_) enter(l[i].node, x);
  }
}

void Decoder::prune_max_active() {
  active_scores_.clear();
  for (int n = next_[head_]; n != tail_; n = next_[n]) active_scores_.push_back(max_[n]);
  const size_t m = static_cast<size_t>(opt_.max_active);
  if (active_scores_.size() < m + 1) return;
  std::nth_element(active_scores_.begin(), active_scores_.begin() + m, active_scores_.end(), std::greater<float>());
  float thresh = active_scores_[m];
  if (!(thresh > LSMALLF)) return;
  for (int n = next_[head_]; n != tail_;) {
    int nx = next_[n];
    if (max_[n] < thresh) detach(n);
    n = nx;
  }
}

// Prunes instances below the beam and passes the exit tokens of the rest
// along their links; instances attached or moved meanwhile are stepped in
// the same pass.
void Decoder::external_pass() {
  for (int n = next_[head_]; n != tail_;) {
    if (max_[n] < gen_thresh_) {
      int nx = next_[n];
      detach(n);
      n = nx;
    } else {
      pass_next_ = n;
      step2(n);
      n = next_[pass_next_];
    }
  }
}

void Decoder::start() {
  next_[head_] = tail_;
  prev_[tail_] = head_;
  std::fill(active_.begin(), active_.end(), 0);
  cache_.reset();
  paths_.clear();
  aligns_.clear();
  alts_.clear();
  rel_pool_.clear();
  gc_threshold_ = opt_.gc_records;
  emitted_ = -1;
  frame_ = 0;
  num_active_ = 0;
  total_active_ = 0;
  attach(net_.initial);
  Tok& t = toks(net_.initial)[0];
  t.like = 0.0;
  t.lm = 0.0f;
  t.path = -1;
  max_[net_.initial] = 0.0f;
  gen_max_ = word_max_ = null_tok();
  gen_thresh_ = word_thresh_ = nthresh_ = LSMALLF;
  external_pass();
}

void Decoder::process(const float* frame) {
  ++frame_;
  obs_ = frame;
  if (opt_.max_active > 0 && num_active_ > opt_.max_active) prune_max_active();
  gen_max_ = word_max_ = null_tok();
  for (int n = next_[head_]; n != tail_; n = next_[n]) {
    if (ntok_)
      info_[n].hmm ? step_hmm1_n(n) : step_word1_n(n);
    else if (info_[n].hmm)
      step_hmm1(n);
    else
      step_word1(n);
  }
  word_thresh_ = static_cast<float>(word_max_.like - opt_.word_beam);
  if (word_thresh_ < LSMALLF) word_thresh_ = LSMALLF;
  gen_thresh_ = static_cast<float>(gen_max_.like - opt_.gen_beam);
  if (gen_thresh_ < LSMALLF) gen_thresh_ = LSMALLF;
  if (ntok_) {
    nthresh_ = static_cast<float>(gen_max_.like - opt_.n_beam);
    if (nthresh_ < LSMALLF / 2) nthresh_ = LSMALLF / 2;
  }
  external_pass();
  if (paths_.size() + aligns_.size() + alts_.size() > gc_threshold_) collect_garbage();
  total_active_ += num_active_;
}

// ---- record pools ----

// Keeps only the path, alternative and alignment records some live token
// (or the streaming output) still refers to, renumbering them in creation
// order.
void Decoder::collect_garbage() {
  std::vector<int>& pmark = gc_marks_;
  pmark.assign(paths_.size(), 0);
  std::vector<int> amark(aligns_.size(), 0), xmark(alts_.size(), 0);
  std::vector<int> todo;
  auto mark_align = [&](int a) {
    while (a >= 0 && !amark[a]) amark[a] = 1, a = aligns_[a].prev;
  };
  auto mark_path = [&](int p) {
    if (p >= 0) todo.push_back(p);
    while (!todo.empty()) {
      p = todo.back();
      todo.pop_back();
      while (p >= 0 && !pmark[p]) {
        pmark[p] = 1;
        mark_align(paths_[p].align);
        for (int x = paths_[p].alt; x >= 0; x = alts_[x].next) {
          xmark[x] = 1;
          mark_align(alts_[x].align);
          if (alts_[x].prev >= 0) todo.push_back(alts_[x].prev);
        }
        p = paths_[p].prev;
      }
    }
  };
  auto mark_tok = [&](const Tok& t) {
    mark_path(t.path);
    mark_align(t.align);
  };
  for (int n = next_[head_]; n != tail_; n = next_[n])
    for (int k = 0; k < nslots_[n]; ++k) {
      mark_tok(toks(n)[k]);
      if (!ntok_) continue;
      const RelTok* r = rels(n) + k * ntok_;
      for (int i = 0; i < nrels(n)[k]; ++i) {
        mark_path(r[i].path);
        mark_align(r[i].align);
      }
    }
  mark_tok(gen_max_);
  mark_path(emitted_);
  int np = 0, na = 0, nx = 0;
  for (size_t a = 0; a < aligns_.size(); ++a) {
    if (!amark[a]) continue;
    AlignRec r = aligns_[a];
    if (r.prev >= 0) r.prev = amark[r.prev] - 1;
    aligns_[na] = r;
    amark[a] = ++na;
  }
  aligns_.resize(na);
  for (size_t p = 0; p < paths_.size(); ++p) {
    if (!pmark[p]) continue;
    PathRec r = paths_[p];
    if (r.prev >= 0) r.prev = pmark[r.prev] - 1;
    if (r.align >= 0) r.align = amark[r.align] - 1;
    paths_[np] = r;
    pmark[p] = ++np;
  }
  paths_.resize(np);
  for (size_t x = 0; x < alts_.size(); ++x) {
    if (!xmark[x]) continue;
    AltRec r = alts_[x];
    if (r.prev >= 0) r.prev = pmark[r.prev] - 1;
    if (r.align >= 0) r.align = amark[r.align] - 1;
    alts_[nx] = r;
    xmark[x] = ++nx;
  }
  alts_.resize(nx);
  for (PathRec& r : paths_)
    if (r.alt >= 0) r.alt = xmark[r.alt] - 1;
  for (AltRec& r : alts_)
    if (r.next >= 0) r.next = xmark[r.next] - 1;
  auto fix = [&](auto& t) {
    if (t.path >= 0) t.path = pmark[t.path] - 1;
    if (t.align >= 0) t.align = amark[t.align] - 1;
  };
  for (int n = next_[head_]; n != tail_; n = next_[n])
    for (int k = 0; k < nslots_[n]; ++k) {
      fix(toks(n)[k]);
      if (!ntok_) continue;
      RelTok* r = rels(n) + k * ntok_;
      for (int i = 0; i < nrels(n)[k]; ++i) fix(r[i]);
    }
  fix(gen_max_);
  if (emitted_ >= 0) emitted_ = pmark[emitted_] - 1;
  gc_threshold_ = std::max<size_t>(opt_.gc_records, 2 * (paths_.size() + aligns_.size() + alts_.size()));
}

// ---- alignments ----

// A word's alignment records (newest first) as segments in time order;
// like is the word's score at its end, prev_path the word before it.
void Decoder::align_segments(int end_frame, int prev_path, int align, double like,
                             std::vector<AlignSeg>& out) const {
  std::vector<AlignSeg> segs;
  int frame = end_frame;
  const AlignRec* pr = nullptr;
  for (int a = align; a >= 0; a = aligns_[a].prev) {
    const AlignRec& al = aligns_[a];
    AlignSeg seg;
    if (al.state < 0) {
      if (!pr) {
        pr = &al;
        continue;
      }
      seg.state = -1;
      seg.hmm = net_.nodes[pr->node].hmm;
      seg.frames = pr->frame - al.frame;
      seg.like = pr->like - al.like;
      pr = &al;
    } else {
      seg.state = al.state;
      seg.hmm = net_.nodes[al.node].hmm;
      seg.frames = frame - al.frame;
      seg.like = like - al.like;
      frame = al.frame;
    }
    segs.push_back(seg);
    like = al.like;
  }
  if (pr) {
    AlignSeg seg;
    seg.state = -1;
    seg.hmm = net_.nodes[pr->node].hmm;
    if (prev_path >= 0) {
      seg.frames = pr->frame - paths_[prev_path].frame;
      seg.like = pr->like - paths_[prev_path].like;
    } else {
      seg.frames = pr->frame;
      seg.like = pr->like;
    }
    segs.push_back(seg);
  }
  out.assign(segs.rbegin(), segs.rend());
}

DecodeResult Decoder::finish(bool force) {
  DecodeResult res;
  res.frames = frame_;
  res.total_active = total_active_;
  const int fin = net_.final;
  const Tok* end = nullptr;
  int end_n = 1;
  const RelTok* end_set = nullptr;
  if (active_[fin] && toks(fin)[1].path >= 0) {
    res.survived = true;
    end = &toks(fin)[1];
    if (ntok_) end_n = nrels(fin)[1], end_set = rels(fin) + ntok_;
  } else if (force && gen_max_.like > LSMALLF) {
    end = &gen_max_;
  }
  if (!end) return res;
  build_lattice(*end, end_n, end_set, res.lattice);
  res.arcs = path_arcs(res.lattice, first_arc_path(res.lattice));
  return res;
}

// ---- streaming ----

std::vector<FinalWord> Decoder::take_final_words() {
  std::vector<FinalWord> out;
  scratch_.clear();
  for (int n = next_[head_]; n != tail_; n = next_[n]) {
    const Tok* t = toks(n);
    for (int k = 0; k < nslots_[n]; ++k) {
      if (!(t[k].like > LSMALLF)) continue;
      if (t[k].path < 0) return out;  // a token without any word yet
      scratch_.push_back(t[k].path);
    }
  }
  if (scratch_.empty()) return out;
  std::sort(scratch_.begin(), scratch_.end());
  scratch_.erase(std::unique(scratch_.begin(), scratch_.end()), scratch_.end());
  int depth = paths_[scratch_[0]].depth;
  for (int p : scratch_) depth = std::min(depth, paths_[p].depth);
  for (int& p : scratch_)
    while (paths_[p].depth > depth) p = paths_[p].prev;
  for (;;) {
    bool same = true;
    for (int p : scratch_) same = same && p == scratch_[0];
    if (same || scratch_[0] < 0) break;
    for (int& p : scratch_) p = paths_[p].prev;
  }
  int lca = scratch_[0];
  if (lca < 0 || lca == emitted_) return out;
  std::vector<int> chain;
  for (int p = lca; p != emitted_ && p >= 0; p = paths_[p].prev) chain.push_back(p);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const PathRec& p = paths_[*it];
    const Pronunciation* pron = net_.nodes[p.node].pron;
    if (!pron) continue;
    FinalWord w;
    w.pron = pron;
    w.end_frame = p.frame;
    double prlk = 0.0;
    if (p.prev >= 0) {
      w.start_frame = paths_[p.prev].frame;
      prlk = paths_[p.prev].like;
    }
    w.score = p.like - prlk;
    out.push_back(w);
  }
  emitted_ = lca;
  return out;
}

}  // namespace ghtk
