#include "htkio/dict/dict_source.h"

#include <cctype>
#include <cstdlib>
#include <vector>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

constexpr size_t kMaxPhones = 256;
constexpr size_t kMaxProns = 400;

void set_case(std::string& s, DictOp op) {
  for (char& c : s)
    c = static_cast<char>(op == DictOp::UW ? std::toupper(static_cast<unsigned char>(c))
                                           : std::tolower(static_cast<unsigned char>(c)));
}

// A probability before the first phone: HDict's rule (strtod reads a number
// at the start; anything after it, or a value outside (0,1], is an error).
bool read_prob(const std::string& s, float& prob) {
  char* end = nullptr;
  const float v = static_cast<float>(std::strtod(s.c_str(), &end));
  if (end == s.c_str()) return false;
  if (v <= 0.0f || v > 1.0f || *end != 0) raise(8050, "ReadDict: Probability malformed " + s);
  prob = v;
  return true;
}

}  // namespace

DictSource::DictSource(std::string text, std::string path, const DictSourceOptions& opt)
    : text_(std::move(text)), path_(std::move(path)), source_(base_name(path_)), opt_(opt),
      src_(text_, path_) {
  for (int i = 0; i < opt_.head_skip; ++i) src_.skip_line();
  next_ = read_entry();
  if (!next_) raise(1413, "CreateBuffer: cannot read first word in dict " + path_);
}

// HDMan's ReadNextWord: comment lines (a comment character first on the
// line, where the reader stands) are skipped, then one entry is read.
std::optional<DictSource::Entry> DictSource::read_entry() {
  int ch;
  while ((ch = src_.get()) != TextSource::kEof) {
    if (opt_.comment_chars.find(static_cast<char>(ch)) == std::string::npos) break;
    src_.skip_line();
  }
  if (ch == TextSource::kEof) return std::nullopt;
  src_.unget(ch);
  std::optional<Entry> e;
  try {
    e = read_fields();
  } catch (HtkError& err) {
    if (!opt_.raw && err.code() == 8050) err.wrap(1413, "ReadNextWord: ReadDictWord failed");
    throw;
  }
  if (!e) return e;
  e->pron.source = source_;
  e->pron.phones.insert(e->pron.phones.begin(), opt_.boundary);
  e->pron.phones.push_back(opt_.boundary);
  if (!e->has_outsym) e->outsym = e->word;
  return e;
}

// HDict's ReadDictWord (raw: HDMan's own reader for IR, no quoting):
// WORD [[OUTSYM]] [PROB] phones... to the newline.
std::optional<DictSource::Entry> DictSource::read_fields() {
  const bool raw = opt_.raw;
  auto next = [&] { return raw ? src_.read_raw_string() : src_.read_string(); };
  const int code = raw ? 1451 : 8050;
  const std::string who = raw ? "ReadNextWord: " : "ReadDict: ";
  Entry e;
  auto w = next();
  if (!w) return std::nullopt;
  e.word = *w;
  if (raw && opt_.input_case) set_case(e.word, *opt_.input_case);
  bool have_prob = false;
  src_.skip_white();
  while (!src_.was_newline) {
    auto s = next();
    if (!s) raise(code, who + "Phone or outsym expected in word " + e.word);
    if (s->size() >= (raw ? 1 : 2) && s->front() == '[' && s->back() == ']') {
      if (e.has_outsym || (!raw && !e.pron.phones.empty()))
        raise(code, who + "Only single outsym allowed for word " + e.word);
      e.outsym = s->substr(1, s->size() - 2);
      e.has_outsym = true;
    } else if (e.pron.phones.empty() && !have_prob && read_prob(*s, e.pron.prob)) {
      have_prob = true;
    } else {
      if (e.pron.phones.size() == kMaxPhones) raise(code, who + "Too many phones in word " + e.word);
      e.pron.phones.push_back(*s);
    }
    src_.skip_white();
  }
  if (!raw && opt_.input_case) set_case(e.word, *opt_.input_case);
  return e;
}

// HDMan's ReadDictProns: the next word with all its consecutive entries.
void DictSource::load_word() {
  if (have_word_ && word_.word > next_->word)
    raise(1452, "ReadDictProns: word " + next_->word + " out of order in dict " + path_);
  have_word_ = true;
  word_.word = next_->word;
  word_.outsym = next_->outsym;
  word_.prons.assign(1, next_->pron);
  const std::string this_word = next_->word;
  next_ = read_entry();
  while (next_ && next_->word == this_word) {
    if (word_.prons.size() == kMaxProns)
      raise(1430, "ReadDictProns: max prons exceeded in word " + this_word + " from dict " + path_);
    word_.prons.push_back(next_->pron);
    next_ = read_entry();
  }
  ++total_words_;
  total_prons_ += static_cast<int>(word_.prons.size());
}

bool DictSource::scan_to(const std::string& reqd) {
  while (next_ && next_->word < reqd) load_word();
  if (!next_ || next_->word != reqd) return false;
  load_word();
  return true;
}

}  // namespace ghtk
