#include "htkio/dict/dict_merge.h"

#include <algorithm>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/base/text_source.h"
#include "htkio/dict/dict_word_edit.h"

namespace ghtk {
namespace {

constexpr size_t kMaxProns = 400;

bool same_phones(const DictPron& a, const DictPron& b) {
  if (a.phones.size() != b.phones.size()) return false;
  for (size_t k = 1; k + 1 < a.phones.size(); ++k)
    if (a.phones[k] != b.phones[k]) return false;
  return true;
}

std::string usage_line(const DictUsage& u) {
  const std::string name = base_name(u.path).substr(0, 12);
  return strf("%12s %9d %10d %10d %10d\n", name.c_str(), u.total_words, u.words_used,
              u.total_prons, u.prons_used);
}

}  // namespace

std::vector<std::string> read_word_column(const std::string& text, const std::string& origin) {
  TextSource src(text, origin);
  std::vector<std::string> out;
  while (auto w = src.read_string()) {
    out.push_back(*w);
    src.skip_line();
  }
  return out;
}

DictMerger::DictMerger(const DictMergeOptions& opt, std::string out_path, DictScript global)
    : opt_(opt), global_(std::move(global)), tally_(opt.phone_list) {
  out_use_.path = std::move(out_path);
  for (const std::string& p : opt_.defined_phones) tally_.define(p);
  if (opt_.word_list) {
    words_ = *opt_.word_list;
    if (!std::is_sorted(words_.begin(), words_.end())) std::sort(words_.begin(), words_.end());
  }
}

void DictMerger::add_source(std::unique_ptr<DictSource> src, DictScript script) {
  Input in{std::move(src), std::move(script), {}};
  in.use.path = in.src->path();
  inputs_.push_back(std::move(in));
}

int DictMerger::active_inputs() const {
  int n = 0;
  for (const Input& in : inputs_) n += in.src->next_word() != nullptr;
  return n;
}

const std::string& DictMerger::lowest_next_word() const {
  const std::string* best = nullptr;
  for (const Input& in : inputs_)
    if (const std::string* w = in.src->next_word(); w && (!best || *w < *best)) best = w;
  return *best;
}

bool DictMerger::fill_inputs(std::vector<bool>& valid) {
  if (opt_.word_list) {
    if (next_listed_ == words_.size()) return false;
    required_ = words_[next_listed_++];
  } else {
    required_ = lowest_next_word();
  }
  for (size_t i = 0; i < inputs_.size(); ++i) {
    valid[i] = inputs_[i].src->scan_to(required_);
  }
  for (Input& in : inputs_) {
    in.use.total_words = in.src->total_words();
    in.use.total_prons = in.src->total_prons();
  }
  return true;
}

void DictMerger::edit(DictWord& w, const DictScript& s, bool is_input, const std::string& name,
                      DictUsage& use, Reporter& rep) {
  DictEditEnv env;
  env.boundary = opt_.boundary;
  env.is_input = is_input;
  env.dict_name = name;
  env.format = [this](const DictWord& x, int margin) { return word_text(x, margin); };
  use.prons_used -= edit_dict_word(w, s, env, rep);
}

void DictMerger::copy_word(Input& in, Reporter& rep) {
  ++out_use_.total_words;
  const DictWord& w = in.src->word();
  if (w.prons.empty()) return;  // HDMan keeps the previous word in its buffer
  const int n = static_cast<int>(w.prons.size());
  ++out_use_.words_used;
  ++in.use.words_used;
  in.use.prons_used += n;
  out_use_.total_prons += n;
  out_use_.prons_used += n;
  if (rep.tracing(kDictWordBuf))
    rep.printf(" copy word %-15s in %s to %s\n", w.word.c_str(), in.use.path.c_str(),
               out_use_.path.c_str());
  out_ = w;
}

void DictMerger::append_word(Input& in, Reporter& rep) {
  const DictWord& w = in.src->word();
  if (w.prons.empty()) return;
  const int n = static_cast<int>(w.prons.size());
  ++in.use.words_used;
  ++out_use_.total_words;
  in.use.prons_used += n;
  out_use_.total_prons += n;
  if (rep.tracing(kDictWordBuf))
    rep.printf(" appd word %-15s in %s to %s\n", w.word.c_str(), in.use.path.c_str(),
               out_use_.path.c_str());
  if (out_.prons.size() + w.prons.size() > kMaxProns)
    raise(1430, "AppendWordBuf: MAXPRONS exceeded");
  if (out_.word != w.word)
    raise(1490, "AppendWordBuf: words differ " + w.word + " vs " + out_.word);
  out_.prons.insert(out_.prons.end(), w.prons.begin(), w.prons.end());
}

void DictMerger::remove_duplicates(Reporter& rep) {
  for (size_t i = out_.prons.size(); i-- > 1;) {
    bool dup = false;
    for (size_t k = 0; k < i && !dup; ++k) dup = same_phones(out_.prons[k], out_.prons[i]);
    if (!dup) continue;
    if (rep.tracing(kDictWordBuf))
      rep.printf(" removing dup %d from word %s in %s\n", static_cast<int>(i), out_.word.c_str(),
                 out_use_.path.c_str());
    out_.prons.erase(out_.prons.begin() + i);
    --out_use_.prons_used;
  }
}

std::string DictMerger::entry_text(const DictWord& w, const DictPron& p, int margin) const {
  std::string s(margin, ' ');
  s += strf("%-15s", rewrite_string(w.word, '\\').c_str());
  if (opt_.out_syms) s += strf(" %-15s", ("[" + rewrite_string(w.outsym, '\\') + "]").c_str());
  if (opt_.probs) s += p.prob <= 1.0f ? strf(" %8.6f", p.prob) : std::string(9, ' ');
  const size_t st = p.phones.front() == opt_.boundary ? 1 : 0;
  const size_t en = p.phones.back() == opt_.boundary ? p.phones.size() - 1 : p.phones.size();
  for (size_t i = st; i < en; ++i) s += " " + rewrite_string(p.phones[i], '\\');
  if (opt_.tag_sources) s += "   [" + rewrite_string(p.source, '\\') + "]";
  return s + "\n";
}

std::string DictMerger::word_text(const DictWord& w, int margin) const {
  std::string s;
  if (opt_.null_output) return s;
  for (const DictPron& p : w.prons)
    if (!p.phones.empty()) s += entry_text(w, p, margin);
  return s;
}

// HDMan's WriteEntry for the output: the phones are counted, and a
// pronunciation whose boundary symbols were edited away is logged.
void DictMerger::write_word() {
  if (opt_.null_output) return;
  for (const DictPron& p : out_.prons) {
    if (p.phones.empty()) continue;
    dict_ += entry_text(out_, p, 0);
    const bool left = p.phones.front() == opt_.boundary;
    const bool right = p.phones.back() == opt_.boundary;
    if (opt_.logging && !left) log_ += "WARNING: no left word bnd in word " + out_.word + "\n";
    if (opt_.logging && !right) log_ += "WARNING: no right word bnd in word " + out_.word + "\n";
    const size_t en = right ? p.phones.size() - 1 : p.phones.size();
    for (size_t i = left ? 1 : 0; i < en; ++i) tally_.put(p.phones[i]);
  }
}

void DictMerger::note_missing(Reporter& rep) {
  if (opt_.logging) {
    if (num_missing_ == 0) log_ += "Missing Words\n-------------\n";
    log_ += required_ + "\n";
  }
  ++num_missing_;
  if (rep.tracing(kDictWordBuf)) rep.printf("%s missing\n", required_.c_str());
}

void DictMerger::trace_valid(const std::vector<bool>& valid, Reporter& rep) const {
  if (rep.tracing(kDictWordBuf)) rep.printf("\n%d:\n", num_out_);
  if (!rep.tracing(kDictValid)) return;
  rep.print(" valid inputs [");
  for (size_t i = 0; i < valid.size(); ++i)
    if (valid[i]) rep.printf(" %d", static_cast<int>(i));
  rep.print("]\n");
}

// One word: from the first source that has it (and the others', -m),
// edited by the global script, written.
void DictMerger::merge_word(const std::vector<bool>& valid, size_t i, Reporter& rep) {
  Input& first = inputs_[i];
  edit(first.src->word(), first.script, true, first.use.path, first.use, rep);
  copy_word(first, rep);
  for (++i; opt_.merge && i < inputs_.size(); ++i) {
    if (!valid[i]) continue;
    edit(inputs_[i].src->word(), inputs_[i].script, true, inputs_[i].use.path, inputs_[i].use, rep);
    append_word(inputs_[i], rep);
  }
  remove_duplicates(rep);
  edit(out_, global_, false, out_use_.path, out_use_, rep);
  remove_duplicates(rep);
  write_word();
}

void DictMerger::run(Reporter& rep) {
  std::vector<bool> valid(inputs_.size());
  while (active_inputs() > 0 && fill_inputs(valid)) {
    ++num_out_;
    trace_valid(valid, rep);
    const size_t i = std::find(valid.begin(), valid.end(), true) - valid.begin();
    if (i == inputs_.size()) note_missing(rep);
    else merge_word(valid, i, rep);
  }
  if (rep.tracing(kDictTop)) {
    if (!opt_.null_output) rep.printf("Dictionary %s created - ", out_use_.path.c_str());
    rep.printf("%d words processed, %d missing\n", num_out_, num_missing_);
  }
}

std::string DictMerger::log_summary() const {
  std::string s = "\nDictionary Usage Statistics\n---------------------------\n";
  s += "  Dictionary    TotalWords WordsUsed  TotalProns PronsUsed\n";
  for (const Input& in : inputs_) s += usage_line(in.use);
  s += usage_line(out_use_);
  s += strf("\n%d words required, %d missing\n\n", num_out_, num_missing_);
  s += tally_.usage_counts();
  s += "\n";
  if (!opt_.null_output) s += "Dictionary " + out_use_.path + " created\n";
  return s;
}

}  // namespace ghtk
