// Token-passing Viterbi decoding over an expanded network, following
// HTK 3.4.1's HRec: a list of active node instances kept in propagation
// order, an internal pass that steps every HMM one frame, then an external
// pass that prunes and passes exit tokens along the network links (through
// word ends and tee models within the frame).
//
// Pruning as HTK: a global beam on every state (-t), a beam on word-end
// tokens relative to the best HMM exit entering a word end (-v), and a cap
// on active instances (-u). Word-end tokens get the insertion penalty (-p)
// and the scaled log pronunciation probability; link LM scores are scaled
// (-s).
//
// The decoder owns all its storage: token slots for every network node are
// made once, so decoding a frame allocates nothing; word-history (path)
// and alignment records live in pools that are compacted when they grow.
// One Decoder decodes one utterance at a time; several Decoders may share
// a Network and DecoderModels across threads.
//
// With n_toks > 1 (HVite -n) each state holds a set of up to n_toks tokens
// with distinct word histories (HTK's TokenSet of relative tokens, merged
// as TokSetMerge does; decoder_nbest.cpp); word ends then record the
// alternatives. The sets of active instances come from a block pool, so
// memory follows the active part of the network. At the end the word-end
// records become a word lattice (decoder_lattice.cpp), whose first path is
// the best one.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "htkio/base/log_math.h"
#include "lattice/decoder/block_pool.h"
#include "lattice/decoder/decoder_models.h"
#include "lattice/decoder/word_lattice.h"
#include "lattice/network/network.h"

namespace ghtk {

struct DecoderOptions {
  double gen_beam = 1.0e10;   // -t (1e10 = off)
  double word_beam = 1.0e10;  // -v
  int max_active = 0;         // -u (0 = no limit)
  double lm_scale = 1.0;      // -s
  double word_pen = 0.0;      // -p
  double pr_scale = 1.0;      // -r
  bool states = false;        // -f: keep state alignment
  bool models = false;        // -m: keep model alignment
  int n_toks = 0;             // -n i: tokens per state (0 or 1: one token)
  double n_beam = 1.0e10;     // beam for the non-best tokens of a set (HVite: the -t beam)
  // Path and alignment records kept before unreferenced ones are
  // reclaimed (the pool then grows to twice what survives).
  size_t gc_records = 1 << 16;
};

struct DecodeResult {
  bool survived = false;     // a token reached the final node
  int frames = 0;
  int64_t total_active = 0;  // sum over frames of active instances (HTK tact)
  std::vector<WordArc> arcs;  // the best path
  WordLattice lattice;        // its words; with n_toks > 1 every recorded alternative
};

// A word made final during streaming: every surviving token shares it.
struct FinalWord {
  const Pronunciation* pron = nullptr;
  int start_frame = 0, end_frame = 0;
  double score = 0;  // the word's total log score, as its label score
};

class Decoder {
 public:
  Decoder(const Network& net, const DecoderModels& models, const DecoderOptions& opt);

  void start();
  // Steps all tokens over one frame of models.vec_size() values.
  void process(const float* frame);
  // Traceback from the final node. With force (HTK's HREC FORCEOUT), an
  // utterance in which no token reached the end gives the best partial
  // hypothesis instead of nothing.
  DecodeResult finish(bool force = false);

  int frame() const { return frame_; }
  int active() const { return num_active_; }
  // Words that every surviving token agrees on and that were not returned
  // before (traceback convergence), oldest first.
  std::vector<FinalWord> take_final_words();

 private:
  struct Tok {
    double like;
    float lm;
    int path;   // index in paths_, -1 none
    int align;  // index in aligns_, -1 none
  };
  struct PathRec {
    int prev;
    int node;
    int frame;
    int align;
    int depth;
    float lm;
    double like;
    int alt = -1;  // first alternative (N-best), index in alts_
  };
  // N-best: a further token that reached a word end (HTK NxtPath).
  struct AltRec {
    int prev;    // its word history
    double like;
    float lm;
    int align;
    int next;    // next alternative of the same word end, -1 none
  };
  // N-best: a token of a set, its score relative to the set's best (HTK RelToken).
  struct RelTok {
    float like;
    float lm;
    int path;
    int align;
    int word;  // the network node of the path's last real word (-1 none)
  };
  struct AlignRec {
    int prev;
    int node;
    int state;  // -1 model end
    int frame;
    double like;
  };
  static constexpr Tok null_tok() { return Tok{LZERO, 0.0f, -1, -1}; }
  static constexpr RelTok rel_max() { return RelTok{0.0f, 0.0f, -1, -1, -1}; }
  static constexpr RelTok rel_null() { return RelTok{LZEROF, 0.0f, -1, -1, -1}; }

  Tok* toks(int node) { return tok_.data() + tok_base_[node]; }
  int exit_slot(int node) const { return nslots_[node] - 1; }
  float outp(int state, const float* frame);

  void attach(int node);
  void detach(int node);
  void move_to_recent(int node, int started_by);
  void reorder(int start);
  float like_to_word(int node) const;
  void step_hmm1(int node);
  void step_hmm2(int node);
  void step_word1(int node);
  void step_word2(int node);
  void step2(int node);
  void external_pass();
  void enter(int node, const Tok& src);
  void prune_max_active();
  int new_align(int node, int state, double like, int frame, int prev);
  void collect_garbage();
  void align_segments(int end_frame, int prev_path, int align, double like,
                      std::vector<AlignSeg>& out) const;

  // N-best token sets (decoder_nbest.cpp).
  RelTok* rels(int node) { return rel_of_[node]; }
  int* nrels(int node) { return nrel_.data() + tok_base_[node]; }
  void init_sets(int node);
  void merge(Tok& res, int& res_n, RelTok* res_set, const Tok& cmp, int src_n,
             const RelTok* src_set);
  void align_all(int node, int state, double like, int frame, Tok& tok, int n, RelTok* set);
  void gather_n(const DecoderHmm& h, int node, int j, Tok& res, int& res_n, RelTok* res_set);
  void step_hmm1_n(int node);
  void step_hmm2_n(int node);
  void step_word1_n(int node);
  void step_word2_n(int node);
  void step2_n(int node);
  void enter_n(int node, const Tok& src, int src_n, const RelTok* src_set);
  void build_lattice(const Tok& end, int end_n, const RelTok* end_set, WordLattice& lat) const;

  const Network& net_;
  const DecoderModels& models_;
  DecoderOptions opt_;
  float scale_, wordpen_, pscale_;

  std::vector<int> tok_base_, nslots_;
  std::vector<const DecoderHmm*> hmm_of_;  // per node, nullptr for word nodes
  // What the passes read of each node, packed (NetNode also holds strings).
  struct NodeInfo {
    int first_link, num_links;
    bool hmm, tr0;
    bool path;        // a word end that records a word (pron or tag)
    bool pron;
    float pron_like;  // scaled log pronunciation probability
  };
  std::vector<NodeInfo> info_;
  std::vector<Tok> tok_;
  // Instance list: node ids, with head_ and tail_ sentinels after them.
  std::vector<int> next_, prev_;
  std::vector<char> active_;
  // Set when a node joins or moves in the list: its successors reached in
  // no time (tee models, word ends) must be moved after it (HTK's ooo).
  std::vector<char> out_of_order_;
  std::vector<float> max_;            // best score within each active instance
  std::vector<float> word_end_like_;  // a wd0 node's score to its word end (HTK's wdlk)
  int head_, tail_;
  int pass_next_ = -1;                // the instance the external pass steps next
  int num_active_ = 0;
  int64_t total_active_ = 0;          // summed over frames, for HTK's Act= figure

  std::vector<Tok> buf_;
  LikelihoodCache cache_;
  const float* obs_ = nullptr;
  int frame_ = 0;

  Tok gen_max_ = null_tok(), word_max_ = null_tok();
  float gen_thresh_ = LSMALLF, word_thresh_ = LSMALLF;

  std::vector<PathRec> paths_;
  std::vector<AlignRec> aligns_;
  size_t gc_threshold_ = 0;            // records kept before the next collection
  std::vector<float> active_scores_;  // instance maxima for -u max-active pruning
  std::vector<int> gc_marks_;         // collect_garbage's mark and remap table

  // N-best state: ntok_ relative tokens per slot, nrel_ of them in use;
  // an active node's slots' sets lie side by side at rel_of_[node].
  int ntok_ = 0;  // 0: one token per state
  float nthresh_ = LSMALLF;
  std::vector<int> nrel_;  // per slot: relative tokens in use
  BlockPool<RelTok> rel_pool_;
  std::vector<RelTok*> rel_of_;
  std::vector<int> buf_n_;
  std::vector<RelTok> buf_rel_, merge_tmp_, pass_tmp_;
  std::vector<int> merge_words_;
  std::vector<AltRec> alts_;

  int emitted_ = -1;        // last path record returned by take_final_words
  std::vector<int> scratch_;
  std::vector<int> reorder_stack_;
};

}  // namespace ghtk
