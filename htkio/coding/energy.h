// Log frame energy and HTK's normalisation of it over a whole file
// (ENORMALISE: the maximum maps to 1, SILFLOOR dB below it is the floor,
// ESCALE scales the rest).
#pragma once

namespace ghtk {

// log(e), or HTK's LZERO (-1e10) for e below its smallest log argument.
float log_energy(float e);
// Normalises e[0], e[step], ... (n values) in place, as NormaliseLogEnergy.
void normalise_log_energy(float* e, long n, int step, float sil_floor, float scale);

}  // namespace ghtk
