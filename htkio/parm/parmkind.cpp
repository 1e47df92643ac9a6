#include "htkio/parm/parmkind.h"

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

const char* const kBaseNames[] = {"WAVEFORM", "LPC",  "LPREFC", "LPCEPSTRA", "LPDELCEP",
                                  "IREFC",    "MFCC", "FBANK",  "MELSPEC",   "USER",
                                  "DISCRETE", "PLP",  "ANON"};

struct QualName {
  ParmKind bit;
  char letter;
};
// HTK's printing order.
const QualName kQuals[] = {{HASENERGY, 'E'}, {HASDELTA, 'D'}, {HASNULLE, 'N'}, {HASACCS, 'A'},
                           {HASTHIRD, 'T'},  {HASCOMPX, 'C'}, {HASCRCC, 'K'},  {HASZEROM, 'Z'},
                           {HASZEROC, '0'},  {HASVQ, 'V'}};

}  // namespace

bool valid_base_kind(ParmKind k) { return base_kind(k) <= ANON; }

std::string kind_to_string(ParmKind k) {
  std::string s = valid_base_kind(k) ? kBaseNames[base_kind(k)] : strf("?%d", base_kind(k));
  for (const auto& q : kQuals)
    if (has(k, q.bit)) {
      s += '_';
      s += q.letter;
    }
  return s;
}

ParmKind kind_from_string(const std::string& text) {
  std::string base = text;
  ParmKind quals = 0;
  while (base.size() > 2 && base[base.size() - 2] == '_') {
    char c = base.back();
    bool found = false;
    for (const auto& q : kQuals)
      if (q.letter == c) {
        quals |= q.bit;
        found = true;
      }
    if (!found) raise(6370, "Str2ParmKind: unknown ParmKind qualifier " + text);
    base.resize(base.size() - 2);
  }
  for (ParmKind i = 0; i <= ANON; ++i)
    if (base == kBaseNames[i]) {
      ParmKind k = i == LPDELCEP ? ParmKind(LPCEPSTRA | HASDELTA) : i;
      return k | quals;
    }
  // HTK silently maps an unknown base name to ANON; a typo in TARGETKIND then
  // passes unnoticed, so we report it.
  raise(6370, "Str2ParmKind: unknown ParmKind " + text);
}

}  // namespace ghtk
