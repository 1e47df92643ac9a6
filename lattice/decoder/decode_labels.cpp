#include "lattice/decoder/decode_labels.h"

#include <cmath>

#include "htkio/base/strings.h"

namespace ghtk {

namespace {

// HTK's label times: node times in seconds (frame * period / 1e7) times
// 1e7, and a segment's end as its start plus its duration, held in single
// precision seconds; printed with %.0f (round to nearest even).
double frame_seconds(int64_t period) { return static_cast<double>(period) / 1.0e7; }
double frame_time(int frame, int64_t period) { return frame * frame_seconds(period) * 1.0e7; }
int64_t printed(double t) { return static_cast<int64_t>(std::nearbyint(t)); }

// HTK's LArcTotLMLike: the scaled LM score in single precision, plus the
// word penalty.
double total_lm(const WordArc& a, const LabelScoring& sc) {
  const float lm = static_cast<float>(a.lmlike) * static_cast<float>(sc.lm_scale);
  return static_cast<double>(lm) + (a.pron ? static_cast<float>(sc.word_pen) : 0.0);
}

// HTK keeps arc and label scores in single precision.
double as_float(double x) { return static_cast<float>(x); }

}  // namespace

std::string tri_strip(const std::string& name) {
  std::string s = name;
  size_t minus = s.find('-');
  if (minus != std::string::npos) s = s.substr(minus + 1);
  size_t plus = s.find('+');
  if (plus != std::string::npos) s = s.substr(0, plus);
  return s;
}

Transcription transcription_from_result(const DecodeResult& res, const DecoderModels& models,
                                        const LabelScoring& sc) {
  LabelList ll;
  // Alignment labels only when every word of the path has them.
  bool states = false, model_level = false;
  for (const WordArc& a : res.arcs) {
    if (a.is_final || !a.pron) continue;
    if (a.align.empty()) {
      states = model_level = false;
      break;
    }
    for (const AlignSeg& s : a.align) (s.state < 0 ? model_level : states) = true;
  }
  const int naux = (states ? 1 : 0) + (model_level ? 1 : 0);
  for (const WordArc& a : res.arcs) {
    if (a.is_final || !a.pron) continue;
    if (naux == 0) {
      const std::string& out = a.pron->output();
      if (out.empty()) continue;
      Label l;
      l.name = out;
      // HTK's LArcTotLike, evaluated in single precision.
      const float lms = static_cast<float>(sc.lm_scale), prs = static_cast<float>(sc.pr_scale);
      const float wp = static_cast<float>(sc.word_pen);
      float tot = static_cast<float>(a.aclike) * 1.0f + static_cast<float>(a.lmlike) * lms;
      tot = tot + static_cast<float>(a.prlike) * prs;
      l.score = tot + wp;
      l.start = printed(frame_time(a.start_frame, sc.period));
      l.end = printed(frame_time(a.end_frame, sc.period));
      ll.labels.push_back(l);
      continue;
    }
    double lm = as_float(total_lm(a, sc));
    bool first = true;
    double start = frame_time(a.start_frame, sc.period);
    std::string model;
    double modlk = 0.0;
    for (const AlignSeg& s : a.align) {
      const std::string& hname = models.hmm(s.hmm).name;
      if (s.state < 0 && states) {
        model = hname;
        modlk = as_float(s.like);
        continue;
      }
      Label l;
      if (s.state < 0)
        l.name = hname;
      else if (model_level)
        l.name = strf("s%d", s.state);
      else
        l.name = strf("%s[%d]", hname.c_str(), s.state);
      l.score = as_float(s.like);
      const float dur = static_cast<float>(s.frames * frame_seconds(sc.period));
      const double end = start + dur * 1.0e7;
      l.start = printed(start);
      l.end = printed(end);
      start = end;
      l.aux_names.assign(naux, "");
      l.aux_scores.assign(naux, 0.0);
      if (first) {
        l.aux_names[naux - 1] = a.pron->word;
        l.aux_scores[naux - 1] = lm;
        first = false;
      }
      if (naux == 2) {
        l.aux_names[0] = model;
        l.aux_scores[0] = modlk;
        model.clear();
        modlk = 0.0;
      }
      ll.labels.push_back(l);
    }
  }
  Transcription t;
  t.alternatives.push_back(std::move(ll));
  return t;
}

void format_transcription(Transcription& t, const std::string& letters, const LabelScoring& sc) {
  auto has = [&](char c) { return letters.find(c) != std::string::npos; };
  const bool both = sc.states && sc.models;
  for (LabelList& ll : t.alternatives) {
    auto& labs = ll.labels;
    if (has('S'))
      for (Label& l : labs) {
        l.score = 0.0;
        for (auto& s : l.aux_scores) s = 0.0;
      }
    if (has('X'))
      for (Label& l : labs) {
        if (sc.states && !sc.models) {
          size_t br = l.name.rfind('[');
          std::string tail = br == std::string::npos ? "" : l.name.substr(br);
          std::string head = br == std::string::npos ? l.name : l.name.substr(0, br);
          l.name = tri_strip(head) + tail;
        } else {
          l.name = tri_strip(l.name);
        }
        for (auto& a : l.aux_names)
          if (!a.empty()) a = tri_strip(a);
      }
    if (has('N')) {
      for (size_t i = 0; i < labs.size(); ++i) {
        Label& l = labs[i];
        auto frames_of = [&](int64_t end) {
          return static_cast<int>(std::floor(static_cast<double>(end - l.start) / sc.period + 0.4));
        };
        int f = frames_of(l.end);
        l.score = f == 0 ? 0.0 : as_float(l.score.value_or(0.0) / f);
        if (both && !l.aux_names.empty() && !l.aux_names[0].empty()) {
          // The model spans this label and the following ones up to the
          // next label that names a model.
          int64_t end = l.end;
          for (size_t k = i + 1; k < labs.size(); ++k) {
            if (!labs[k].aux_names.empty() && !labs[k].aux_names[0].empty()) break;
            end = labs[k].end;
          }
          int mf = frames_of(end);
          l.aux_scores[0] = mf == 0 ? 0.0 : as_float(l.aux_scores[0].value_or(0.0) / mf);
        }
      }
    }
    if (has('T'))
      for (Label& l : labs) l.start = l.end = -1;
    if (has('C'))
      for (Label& l : labs) {
        l.start += sc.period / 2;
        l.end -= sc.period / 2;
      }
    if (has('W'))
      for (Label& l : labs)
        if (!l.aux_names.empty()) l.aux_names.back().clear();
    if (has('M') && both)
      for (Label& l : labs)
        if (l.aux_names.size() == 2) {
          l.aux_names[0] = l.aux_names[1];
          l.aux_scores[0] = l.aux_scores[1];
          l.aux_names[1].clear();
        }
  }
}

}  // namespace ghtk
