#include "lattice/wordnet/sentence_gen.h"

#include <cmath>
#include <set>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

SentenceGenResult generate_sentences(const Lattice& in, const Dictionary& dict, const SentenceGenOptions& opt,
                               const std::string& lat_name, const std::string& dict_name) {
  const Lattice lat = expand_sublattices(in);
  const int start = lat.start_node();
  if (start < 0) raise(3420, "GenSent: network has no start node");
  // HTK's reader puts each link at the head of its start node's list, so
  // successors are tried in reverse file order.
  std::vector<std::vector<const SlfLink*>> foll(lat.nodes.size());
  for (auto it = lat.links.rbegin(); it != lat.links.rend(); ++it) foll[it->start].push_back(&*it);

  SentenceGenResult res;
  std::string& out = res.output;
  Rand48 rng(opt.seed);
  const bool quiet = opt.quiet || (opt.trace & 2);
  double ps_sum = 0;
  long len_sum = 0;
  int min_len = 100000, max_len = 0;
  if (opt.trace & 1)
    out += strf("HSGen %d sents from lattice %s/dictionary %s\n", opt.count, lat_name.c_str(),
                dict_name.c_str());

  auto print_word = [&](const SlfNode& n) {
    const auto* prons = dict.find(n.word);
    if (!prons || prons->empty()) out += n.word + " ";
    else if (!(*prons)[0].output().empty()) out += (*prons)[0].output() + " ";
  };
  // RandSucc/Select: uniform unless the links carry LM scores.
  auto next_node = [&](int node) -> int {
    const auto& f = foll[node];
    const int nf = static_cast<int>(f.size());
    if (nf == 0) return -1;
    int sel = 1;
    float prob = 0.0f;
    if (nf > 1) {
      float sum = 0.0f;
      for (const SlfLink* l : f) sum += static_cast<float>(l->lm);
      if (sum == 0.0f) {
        float x = static_cast<float>(rng.next()) * nf;
        sel = static_cast<int>(x + 1);
        if (sel > nf) sel = nf;
        prob = static_cast<float>(-std::log(1.0 / static_cast<float>(nf)));
      } else {
        std::vector<float> w(nf);
        float s = 0.0f;
        for (int i = 0; i < nf; ++i) s += (w[i] = static_cast<float>(std::exp(static_cast<float>(f[i]->lm))));
        float c = 0.0f;
        for (int i = 0; i < nf; ++i) c = w[i] = c + w[i] / s;
        float x = static_cast<float>(rng.next());
        int i = 0;
        for (; i < nf; ++i) {
          prob = -static_cast<float>(f[i]->lm);
          if (x <= w[i] || i == nf - 1) break;
        }
        sel = i + 1;
      }
    }
    if (opt.stats) ps_sum += prob;
    if (opt.trace & 2) {
      out += "  preds:";
      for (const SlfLink* l : f) out += " " + lat.nodes[l->end].word;
      out += ": choose " + lat.nodes[f[sel - 1]->end].word + "\n";
    }
    return f[sel - 1]->end;
  };

  for (int s = 1; s <= opt.count; ++s) {
    if (opt.trace & 1) out += strf("Sentence %d:\n", s);
    if (opt.line_numbers && !quiet) out += strf("%d. ", s);
    WordSeq words;
    int len = 0;
    for (int n = start; n >= 0; n = next_node(n)) {
      if (lat.nodes[n].is_null()) continue;
      ++len;
      if (!quiet) print_word(lat.nodes[n]);
      if (opt.keep_sentences) words.push_back(lat.nodes[n].word);
    }
    if (!quiet) out += "\n";
    if (opt.keep_sentences) res.sentences.push_back(std::move(words));
    len_sum += len;
    max_len = std::max(max_len, len);
    min_len = std::min(min_len, len);
  }
  res.min_len = min_len;
  res.max_len = max_len;
  res.average_len = static_cast<float>(len_sum) / opt.count;
  if (opt.stats) {
    std::set<std::string> used;
    int nulls = 0;
    for (const auto& n : lat.nodes) {
      if (n.is_null()) ++nulls;
      else used.insert(n.word);
    }
    out += strf("Number of Nodes = %d [%d null], Vocab Size = %d\n",
                static_cast<int>(lat.nodes.size()), nulls, static_cast<int>(used.size()));
    double e = ps_sum / len_sum;
    res.perplexity = std::exp(e);
    res.entropy = e / std::log(2.0);
    out += strf("Entropy = %f,  Perplexity = %f\n", res.entropy, res.perplexity);
    out += strf("%d Sentences: average len = %.1f, min=%d, max=%d\n", opt.count,
                res.average_len, min_len, max_len);
  }
  return res;
}

}  // namespace ghtk
