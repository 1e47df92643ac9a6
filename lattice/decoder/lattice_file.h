// HVite's lattice files (-z ext, -q letters): the decoder's word lattice as
// SLF, with the header and fields HTK's WriteLattice gives it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "htkio/slf/slf.h"
#include "lattice/decoder/decoder.h"

namespace ghtk {

// Which fields to write; the default is HTK's (times, variants, acoustic
// and LM scores, alignments with durations and scores).
struct LatticeFields {
  bool words_on_links = false;  // A
  bool binary = false;          // B
  bool times = true;            // t
  bool variants = true;         // v
  bool acoustic = true;         // a
  bool lm = true;               // l
  bool align = true;            // d
  bool align_dur = true;        // m
  bool align_like = true;       // n
  bool pron = false;            // r
  // HVite -q: only the fields named (unknown letters ignored, as HTK).
  static LatticeFields from_letters(const std::string& letters);
};

struct LatticeHeader {
  std::string utterance;  // the data file
  std::string lmname;     // the network (-w); empty when aligning
  std::string vocab;      // the dictionary
  int64_t period = 100000;  // frame period, 100 ns units
  bool model_level = false; // -m: state segments named sN instead of hmm[N]
};

Lattice slf_from_word_lattice(const WordLattice& lat, const DecoderModels& models,
                              const LatticeFields& fields, const LatticeHeader& head);
std::string format_hvite_lattice(const WordLattice& lat, const DecoderModels& models,
                                 const LatticeFields& fields, const LatticeHeader& head);

}  // namespace ghtk
