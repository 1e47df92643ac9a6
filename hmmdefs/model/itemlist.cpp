#include "hmmdefs/model/itemlist.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstring>
#include <deque>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/labels/label.h"

namespace ghtk {

namespace {

enum class Key { TransP, State, Dur, Weights, Mix, Mean, Stream, Cov };

class Parser {
 public:
  Parser(const std::string& text, size_t& pos, HmmSet& hs, char type, bool physical)
      : text_(text), pos_(pos), start_(pos), hs_(hs), type_(type), name_type_(physical ? 'h' : 'l') {
    for (const HmmDef* h : hs.physical_hmms()) {
      max_states_ = std::max(max_states_, h->num_states);
      for (int i = 1; i + 1 < h->num_states; ++i)
        for (const StreamElem& se : h->states[i]->streams)
          max_mixes_ = std::max(max_mixes_, se.num_mix());
    }
  }

  ItemList parse() {
    skip();
    if (ch() != '{') error("{ expected");
    next();
    item_set();
    skip();
    while (ch() == ',') {
      next();
      item_set();
      skip();
    }
    if (ch() != '}') error("} expected");
    next();
    ItemList l;
    l.type = type_;
    l.items.assign(items_.begin(), items_.end());
    return l;
  }

 private:
  int ch() const { return pos_ < text_.size() ? static_cast<unsigned char>(text_[pos_]) : EOF; }
  void next() { ++pos_; }
  void skip() {
    while (ch() != EOF && std::isspace(ch())) next();
  }
  [[noreturn]] void error(const char* what) {
    const std::string seen = text_.substr(start_, pos_ - start_);
    raise(7230, strf("EdError: item list parse error: %s in \"%s\"", what, seen.c_str()));
  }
  void chk_type(char t) {
    if (type_ == ' ' || (type_ == 'a' && (t == 'v' || t == 'i' || t == 'c' || t == 'x')))
      type_ = t;
    else if (t != type_)
      raise(7231, strf("ChkType: Attempt to form list from different types %c and %c", t, type_));
  }
  // HTK's GetAlpha: a (possibly quoted) name ending at space or .,)}
  std::string alpha() {
    skip();
    std::string s;
    int q = 0;
    if (ch() == '"' || ch() == '\'') q = ch(), next();
    for (;;) {
      if (ch() == EOF) {
        if (q) error("closing quote expected");
        return s;
      }
      if (q) {
        if (ch() == q) {
          next();
          return s;
        }
      } else if (std::isspace(ch()) || std::strchr(".,)}", ch())) {
        return s;
      }
      if (ch() == '\\') {
        next();
        if (ch() >= '0' && ch() <= '7' && pos_ + 2 < text_.size()) {
          int n = 0;
          for (int k = 0; k < 3; ++k) {
            if (ch() < '0' || ch() > '7') error("Octal digit expected");
            n = n * 8 + (ch() - '0');
            next();
          }
          s += static_cast<char>(n);
          continue;
        }
      }
      s += static_cast<char>(ch());
      next();
    }
  }
  int integer(int lo, int hi) {
    skip();
    if (!std::isdigit(ch())) error("Int expected");
    long v = 0;
    int n = 0;
    while (std::isdigit(ch())) {
      if (++n > 19) error("Integer too long!");
      // 19 digits can exceed a long: saturate (the value is clamped below).
      v = v > (LONG_MAX - 9) / 10 ? LONG_MAX : v * 10 + (ch() - '0');
      next();
    }
    return static_cast<int>(std::clamp<long>(v, lo, hi));
  }
  Key key() {
    skip();
    if (!std::isalpha(ch())) error("Keyword expected");
    std::string k;
    while (std::isalpha(ch())) k += static_cast<char>(std::toupper(ch())), next();
    static const char* names[] = {"TRANSP", "STATE", "DUR", "WEIGHTS", "MIX", "MEAN", "STREAM", "COV"};
    for (int i = 0; i < 8; ++i)
      if (k == names[i]) return static_cast<Key>(i);
    error("Unknown Keyword");
  }
  // "[a-b,c]" as a membership table 1..n.
  std::vector<char> index(int n) {
    std::vector<char> set(n + 1, 0);
    skip();
    if (ch() != '[') error("[ expected");
    next();
    for (;;) {
      const int a = integer(1, n);
      skip();
      int b = a;
      if (ch() == '-') next(), b = integer(1, n);
      for (int i = a; i <= b; ++i) set[i] = 1;
      skip();
      if (ch() != ',') break;
      next();
    }
    if (ch() != ']') error("] expected");
    next();
    return set;
  }
  static bool member(const std::vector<char>& s, int i) {
    return i >= 1 && i < static_cast<int>(s.size()) && s[i];
  }

  // Models named by one identifier: an exact logical (physical) name, or
  // all such names matching a pattern in table order. HTK prepends each.
  void ident(std::deque<HmmDef*>& models) {
    const std::string pat = alpha();
    if (pat.find_first_of("*?%") == std::string::npos) {
      if (MacroEntry* m = hs_.find_macro(name_type_, pat)) models.push_front(m->hmm.get());
      return;
    }
    for (MacroEntry* m : hs_.table_order())
      if (m->type == name_type_ && pattern_match(m->name, pat)) models.push_front(m->hmm.get());
  }
  void add(Item it) { items_.push_front(it); }

  void item_set() {
    std::deque<HmmDef*> models;
    skip();
    if (ch() == '(') {
      next();
      ident(models);
      skip();
      while (ch() == ',') next(), ident(models), skip();
      if (ch() != ')') error(") expected");
      next();
    } else {
      ident(models);
    }
    skip();
    if (ch() != '.') {  // the models themselves, appended
      chk_type('h');
      for (HmmDef* h : models) items_.push_back(Item{h});
      return;
    }
    next();
    switch (key()) {
      case Key::TransP:
        chk_type('t');
        for (HmmDef* h : models) add(Item{h});
        break;
      case Key::State:
        state(models);
        break;
      default:
        error("State or TransP expected");
    }
  }

  void state(const std::deque<HmmDef*>& models) {
    const std::vector<char> states = index(max_states_);
    skip();
    if (ch() != '.') {
      chk_type('s');
      for (HmmDef* h : models)
        for (int j = 2; j < h->num_states; ++j)
          if (member(states, j)) add(Item{h, j});
      return;
    }
    next();
    const Key k = key();
    if (k != Key::Mix && k != Key::Stream) error("dur, weight, stream or mix expected");
    std::vector<char> streams(2, 0);
    streams[1] = 1;
    if (k == Key::Stream) {
      streams = index(std::max(1, hs_.opts.num_streams()));
      skip();
      if (ch() != '.') error(". expected after stream spec");
      next();
      if (key() != Key::Mix) error("Mix expected after Stream index");
    }
    skip();
    if (ch() == '[') {
      mix(models, states, streams);
      return;
    }
    chk_type('p');
    for (HmmDef* h : models)
      for (int j = 2; j < h->num_states; ++j)
        if (member(states, j))
          for (int s = 1; s <= static_cast<int>(h->states[j - 1]->streams.size()); ++s)
            if (member(streams, s)) add(Item{h, j, s});
  }

  void mix(const std::deque<HmmDef*>& models, const std::vector<char>& states,
           const std::vector<char>& streams) {
    const std::vector<char> mixes = index(std::max(1, max_mixes_));
    skip();
    char what = 'm';
    if (ch() == '.') {
      next();
      switch (key()) {
        case Key::Mean: what = 'u'; break;
        case Key::Cov: what = 'a'; break;
        default: error("Mean or Cov expected");
      }
    }
    chk_type(what);
    for (HmmDef* h : models)
      for (int j = 2; j < h->num_states; ++j) {
        if (!member(states, j)) continue;
        const StateInfo& si = *h->states[j - 1];
        for (int s = 1; s <= static_cast<int>(si.streams.size()); ++s) {
          if (!member(streams, s)) continue;
          const StreamElem& se = si.streams[s - 1];
          for (int m = 1; m <= se.num_mix(); ++m) {
            if (!(se.mix[m - 1].weight > MINMIX) || !member(mixes, m)) continue;
            if (what == 'a') {
              const CovKind ck = se.mix[m - 1].pdf->ckind;
              chk_type(ck == CovKind::Full ? 'i' : ck == CovKind::LLT ? 'c' : 'v');
            }
            add(Item{h, j, s, m});
          }
        }
      }
  }

  const std::string& text_;
  size_t& pos_;
  size_t start_;
  HmmSet& hs_;
  char type_;
  char name_type_;  // 'l': logical names, 'h': physical ones
  int max_states_ = 0, max_mixes_ = 0;
  std::deque<Item> items_;
};

}  // namespace

ItemList parse_item_list(const std::string& text, size_t& pos, HmmSet& hs, char type,
                         bool physical) {
  return Parser(text, pos, hs, type, physical).parse();
}

}  // namespace ghtk
