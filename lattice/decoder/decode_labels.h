// Turning a decoder traceback into the labels HVite writes: HTK's
// TranscriptionFromLattice (one label per word, or per state / model with
// the word as an auxiliary label on its first segment) and
// FormatTranscription (the -o letters N S C T W M X).
#pragma once
#include <cstdint>
#include <string>

#include "htkio/labels/label.h"
#include "lattice/decoder/decoder.h"

namespace ghtk {

struct LabelScoring {
  double lm_scale = 1.0, word_pen = 0.0, pr_scale = 1.0;
  bool states = false, models = false;  // -f, -m
  int64_t period = 100000;              // frame period, 100 ns units
};

// The labels of the best path (the final arc carries no label).
Transcription transcription_from_result(const DecodeResult& res, const DecoderModels& models,
                                        const LabelScoring& sc);

// Applies HVite's -o letters, as HTK does, in HTK's order; letters HTK
// does not know are ignored.
void format_transcription(Transcription& t, const std::string& letters, const LabelScoring& sc);

// "Strips" a context-dependent name: "a-b+c" -> "b" (HTK's TriStrip).
std::string tri_strip(const std::string& name);

}  // namespace ghtk
