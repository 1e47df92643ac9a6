// Per-frame signal conditioning as HSigP/HParm do it: zero mean
// (ZMEANSOURCE), first-order pre-emphasis (PREEMCOEF) and the Hamming
// window (USEHAMMING, its table computed once per frame size).
#pragma once
#include <vector>

namespace ghtk {

// Subtracts the frame's mean (summed in float, as HParm's ZeroMeanFrame).
void zero_mean_frame(float* s, int n);
// s[i] -= k s[i-1] from the end, then s[0] *= 1 - k.
void pre_emphasise(float* s, int n, float k);
// HTK's Hamming window 0.54 - 0.46 cos(2 pi i / (n - 1)).
std::vector<float> hamming_window(int n);

}  // namespace ghtk
