// HTK parameter kinds: a base kind in the low 6 bits plus qualifier bits,
// with HTK's spelling ("MFCC_E_D_A") in HTK's qualifier order.
#pragma once
#include <cstdint>
#include <string>

namespace ghtk {

using ParmKind = uint16_t;

enum BaseKind : ParmKind {
  WAVEFORM = 0, LPC = 1, LPREFC = 2, LPCEPSTRA = 3, LPDELCEP = 4, IREFC = 5, MFCC = 6,
  FBANK = 7, MELSPEC = 8, USER = 9, DISCRETE = 10, PLP = 11, ANON = 12
};

enum Qualifier : ParmKind {
  HASENERGY = 0100, HASNULLE = 0200, HASDELTA = 0400, HASACCS = 01000, HASCOMPX = 02000,
  HASZEROM = 04000, HASCRCC = 010000, HASZEROC = 020000, HASVQ = 040000, HASTHIRD = 0100000
};

constexpr ParmKind BASEMASK = 077;
inline ParmKind base_kind(ParmKind k) { return k & BASEMASK; }
inline bool has(ParmKind k, ParmKind q) { return (k & q) != 0; }

// "USER_D_A" in HTK's qualifier order (_E _D _N _A _T _C _K _Z _0 _V).
// A base code beyond ANON (corrupt header) is spelt as HTK cannot: "?<n>".
std::string kind_to_string(ParmKind k);
// Parses "BASE_Q_Q...". LPDELCEP reads as LPCEPSTRA_D, as in HTK. Throws
// HtkError 6370 for an unknown qualifier or base name.
ParmKind kind_from_string(const std::string& s);
// True if the base code is one of HTK's 13 kinds.
bool valid_base_kind(ParmKind k);

}  // namespace ghtk
