// Output probabilities of the streams of tied-mixture (TIEDHS) and
// discrete (DISCRETEHS) sets, as HTK's HModel computes them: a tied stream
// weighs the pool Gaussians that one frame's PrecomputeTMix kept (the best
// topM, or those within tmThresh of the best), scaled by the best; a
// discrete stream looks up its VQ symbol's stored short.
#pragma once
#include <vector>

#include "hmmdefs/model/hmmset.h"

namespace ghtk {

// HTK DProb2Short: DLOGSCALE * log(p), DLOGZERO for p <= 1e-6 (MINDLOGP).
short dprob_to_short(float p);
// HTK Short2DProb: the probability of a stored short (LZERO for DLOGZERO).
double short_to_dprob(short s);

// log b(symbol) of a discrete stream, symbol 1-based. With discrete_lzero
// (HMODEL: DISCRETELZERO) DLOGZERO gives LZERO, else 32767/DLOGSCALE.
double discrete_log_prob(const StreamElem& se, int symbol, bool discrete_lzero);

// One frame's pool probabilities (HTK TMixRec probs/topM/maxP).
struct TiedFrame {
  struct Entry {
    short index;   // pool Gaussian, 1-based
    float prob;    // exp(log p - max_log), 0 below MINEARG
  };
  std::vector<Entry> top;     // the kept Gaussians, best first
  float max_log = 0.0f;       // log p of the best Gaussian
};

// HTK PrecomputeTMix for one stream: x is the stream's part of the frame;
// top_m > 0 keeps that many, else those within threshold of the best.
void precompute_tied(const TiedPool& pool, const float* x, float threshold, int top_m, TiedFrame& out);

// log b(x) of a tied stream: log(sum of weight * prob) + max_log, LZERO
// when the sum is below MINLARG.
double tied_log_prob(const TiedFrame& f, const StreamElem& se);

}  // namespace ghtk
