#include "lattice/decoder/lattice_file.h"

#include <algorithm>
#include <numeric>

#include "htkio/base/strings.h"

namespace ghtk {

LatticeFields LatticeFields::from_letters(const std::string& letters) {
  LatticeFields f;
  f.times = f.variants = f.acoustic = f.lm = f.align = f.align_dur = f.align_like = false;
  for (char c : letters) {
    switch (c) {
      case 'A': f.words_on_links = true; break;
      case 'B': f.binary = true; break;
      case 't': f.times = true; break;
      case 'v': f.variants = true; break;
      case 'a': f.acoustic = true; break;
      case 'l': f.lm = true; break;
      case 'd': f.align = true; break;
      case 'm': f.align_dur = true; break;
      case 'n': f.align_like = true; break;
      case 'r': f.pron = true; break;
      default: break;
    }
  }
  return f;
}

namespace {

// HTK's d= field: ":label[,dur][,like]:" per segment.
std::string align_field(const LatticeArc& a, const DecoderModels& models,
                        const LatticeFields& f, const LatticeHeader& head, double frame_dur) {
  std::string out = ":";
  for (const AlignSeg& s : a.align) {
    const std::string& name = models.hmm(s.hmm).name;
    if (s.state < 0)
      out += name;
    else if (head.model_level)
      out += strf("s%d", s.state);
    else
      out += strf("%s[%d]", name.c_str(), s.state);
    if (f.align_dur) out += strf(",%.2f", static_cast<float>(s.frames * frame_dur));
    if (f.align_like) out += strf(",%.2f", static_cast<float>(s.like));
    out += ':';
  }
  return out;
}

}  // namespace

Lattice slf_from_word_lattice(const WordLattice& wl, const DecoderModels& models,
                              const LatticeFields& f, const LatticeHeader& head) {
  const double frame_dur = static_cast<double>(head.period) / 1.0e7;
  const int nn = static_cast<int>(wl.nodes.size());
  const int na = static_cast<int>(wl.arcs.size());
  // HTK's order: nodes by time, then score, then number; arcs by end node,
  // then start node, then number.
  auto time_of = [&](int i) { return wl.nodes[i].frame * frame_dur; };
  std::vector<int> order(nn), rank(nn);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (time_of(a) != time_of(b)) return time_of(a) < time_of(b);
    if (wl.nodes[a].score != wl.nodes[b].score) return wl.nodes[a].score < wl.nodes[b].score;
    return a < b;
  });
  for (int i = 0; i < nn; ++i) rank[order[i]] = i;
  std::vector<int> arcs(na);
  std::iota(arcs.begin(), arcs.end(), 0);
  std::sort(arcs.begin(), arcs.end(), [&](int a, int b) {
    const LatticeArc &x = wl.arcs[a], &y = wl.arcs[b];
    if (rank[x.end] != rank[y.end]) return rank[x.end] < rank[y.end];
    if (rank[x.start] != rank[y.start]) return rank[x.start] < rank[y.start];
    return a < b;
  });

  Lattice lat;
  lat.utterance = head.utterance;
  lat.lmname = head.lmname;
  lat.vocab = head.vocab;
  lat.prscale = wl.pr_scale;
  lat.acscale = wl.ac_scale;
  if (!head.lmname.empty()) {
    lat.lmscale = wl.lm_scale;
    lat.wdpenalty = wl.word_pen;
  }
  for (int i : order) {
    const LatticeNode& n = wl.nodes[i];
    SlfNode s;
    s.no_word = !n.has_word;
    if (n.pron) s.word = n.pron->word;
    s.variant = n.variant;  // printed for a wordless node only on links (-q A), as HTK
    s.time = time_of(i);
    lat.nodes.push_back(std::move(s));
  }
  for (int i : arcs) {
    const LatticeArc& a = wl.arcs[i];
    SlfLink l;
    l.start = rank[a.start];
    l.end = rank[a.end];
    l.acoustic = a.aclike;
    // Without a network name HTK writes the scaled LM score and penalty.
    l.lm = head.lmname.empty() ? static_cast<double>(a.lmlike * wl.lm_scale + wl.word_pen)
                               : static_cast<double>(a.lmlike);
    l.pron = a.prlike;
    if (!a.align.empty()) l.align = align_field(a, models, f, head, frame_dur);
    lat.links.push_back(std::move(l));
  }
  return lat;
}

std::string format_hvite_lattice(const WordLattice& wl, const DecoderModels& models,
                                 const LatticeFields& f, const LatticeHeader& head) {
  SlfWriteOptions w;
  w.times = f.times;
  w.variants = f.variants;
  w.lm = f.lm;
  w.acoustic = f.acoustic;
  w.pron = f.pron;
  w.align = f.align;
  w.words_on_links = f.words_on_links;
  w.binary = f.binary;
  w.sort = false;  // already in HTK's order
  return format_slf(slf_from_word_lattice(wl, models, f, head), w);
}

}  // namespace ghtk
