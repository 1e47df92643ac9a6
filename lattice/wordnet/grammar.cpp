#include "lattice/wordnet/grammar.h"

#include <cctype>
#include <cmath>
#include <deque>
#include <map>
#include <unordered_map>

#include "htkio/base/strings.h"
#include "lattice/wordnet/grammar_net.h"

namespace ghtk {

std::string GrammarError::caret() const {
  std::string s = line_text_ + "\n";
  s.append(column_ > 1 ? column_ - 1 : 0, ' ');
  return s + "^";
}

namespace {

using namespace hparse;

// ------------------------------------------------------------ scanner

enum class Sym { Name, Var, LPar, RPar, LBrace, RBrace, LAng, RAng, LBrak, RBrak,
                 LTri, RTri, Eq, Semi, Bar, Percent, Eof };

// HTK's grammar scanner: names run to white space or a meta character
// ({}[]<>()=;|/%), a backslash escapes the next character, names are cut
// at 80 characters, /* */ comments anywhere.
class Scanner {
 public:
  Scanner(const std::string& text, std::string origin) : text_(text), origin_(std::move(origin)) {
    next_char();
  }

  Sym sym = Sym::Eof;
  std::string ident;
  int sym_line = 1, sym_col = 1;

  void next() {
    while (std::isspace(static_cast<unsigned char>(ch_)) || (ch_ == '/' && peek() == '*')) {
      if (ch_ != '/') {
        next_char();
        continue;
      }
      int l = line_, c = col_;
      next_char();
      next_char();
      while (!(ch_ == '*' && peek() == '/')) {
        if (ch_ == 0) {
          sym_line = l;
          sym_col = c;
          error("Unterminated comment");
        }
        next_char();
      }
      next_char();
      next_char();
    }
    sym_line = line_;
    sym_col = col_;
    switch (ch_) {
      case '$': next_char(); read_ident(); sym = Sym::Var; break;
      case '(': next_char(); sym = Sym::LPar; break;
      case ')': next_char(); sym = Sym::RPar; break;
      case '<':
        next_char();
        if (ch_ == '<') { sym = Sym::LTri; next_char(); } else sym = Sym::LAng;
        break;
      case '>':
        next_char();
        if (ch_ == '>') { sym = Sym::RTri; next_char(); } else sym = Sym::RAng;
        break;
      case '{': next_char(); sym = Sym::LBrace; break;
      case '}': next_char(); sym = Sym::RBrace; break;
      case '[': next_char(); sym = Sym::LBrak; break;
      case ']': next_char(); sym = Sym::RBrak; break;
      case '=': next_char(); sym = Sym::Eq; break;
      case ';': next_char(); sym = Sym::Semi; break;
      case '|': next_char(); sym = Sym::Bar; break;
      case '%': next_char(); sym = Sym::Percent; break;
      case 0: sym = Sym::Eof; break;
      default: read_ident(); sym = Sym::Name; break;
    }
  }

  [[noreturn]] void error(const std::string& what) const {
    std::string msg = strf("ParseError: %s at line %d, column %d of %s", what.c_str(), sym_line,
                           sym_col, origin_.c_str());
    throw GrammarError(3150, msg, sym_line, sym_col, line_text(sym_line));
  }

 private:
  static bool is_meta(char c) {
    return std::isspace(static_cast<unsigned char>(c)) || c == '{' || c == '}' || c == '[' ||
           c == ']' || c == '<' || c == '>' || c == '(' || c == ')' || c == '=' || c == ';' ||
           c == '|' || c == '/' || c == '%';
  }

  void read_ident() {
    ident.clear();
    do {
      if (ch_ == '\\') next_char();
      if (ident.size() < 80) ident += ch_;
      next_char();
    } while (!is_meta(ch_) && ch_ != 0);
  }

  // A newline reads as a space; the end of the text (or a NUL) as 0.
  void next_char() {
    if (pos_ >= text_.size()) {
      if (ch_ != 0 || col_ == 0) ++col_;  // the end sits after the last character
      ch_ = 0;
      return;
    }
    if (pos_ > 0 && text_[pos_ - 1] == '\n') {
      ++line_;
      col_ = 0;
    }
    ch_ = text_[pos_++];
    ++col_;
    if (ch_ == '\n') ch_ = ' ';
  }
  // The character after ch_ on the same line (HTK looks only there).
  char peek() const {
    return pos_ < text_.size() && text_[pos_] != '\n' ? text_[pos_] : ' ';
  }

  std::string line_text(int line) const {
    size_t b = 0;
    for (int l = 1; l < line && b != std::string::npos; ++l) {
      b = text_.find('\n', b);
      if (b != std::string::npos) ++b;
    }
    if (b == std::string::npos) return "";
    size_t e = text_.find('\n', b);
    return text_.substr(b, e == std::string::npos ? std::string::npos : e - b);
  }

  const std::string& text_;
  std::string origin_;
  size_t pos_ = 0;
  char ch_ = ' ';
  int line_ = 1, col_ = 0;
};

// ------------------------------------------------------------ parser

class Parser {
 public:
  Parser(Builder& b, Scanner& s) : b_(b), s_(s) {}

  // {subnet} "(" expr ")" EOF
  Net network() {
    while (s_.sym != Sym::LPar && s_.sym != Sym::Eof) subnet();
    b_.chain = nullptr;
    if (s_.sym != Sym::LPar) s_.error("( expected");
    s_.next();
    Node* entry = b_.create(b_.kEnter, &b_.chain, kChunk, 1);
    Node* exit = b_.create(b_.kExit, &b_.chain, 1, kChunk);
    Node *hd, *tl;
    expr(hd, tl);
    b_.join(entry, hd);
    b_.join(tl, exit);
    if (s_.sym != Sym::RPar) s_.error(") expected");
    s_.next();
    if (s_.sym != Sym::Eof) s_.error("Garbage at end of file");
    b_.expand_subnets(&b_.chain);
    return Net{entry, exit, b_.chain};
  }

 private:
  void subnet() {
    if (s_.sym != Sym::Var) s_.error("variable expected");
    int name = b_.intern(s_.ident);
    s_.next();
    if (s_.sym != Sym::Eq) s_.error("= expected");
    s_.next();
    b_.chain = nullptr;
    Node *hd, *tl;
    expr(hd, tl);
    if (s_.sym != Sym::Semi) s_.error("; expected");
    s_.next();
    b_.define(name, Net{hd, tl, b_.chain});
  }

  void expr(Node*& hd, Node*& tl) {
    // Each bracket is a level of recursion here and in the network
    // passes; HTK overflows its stack from about 50,000 levels.
    struct Level {
      int& depth;
      explicit Level(int& d) : depth(++d) {}
      ~Level() { --depth; }
    } level(depth_);
    if (depth_ > kMaxNesting) s_.error(strf("Grammar nested more than %d deep", kMaxNesting));
    Node *hd2, *tl2;
    sequence(hd2, tl2);
    hd = b_.glue();
    tl = b_.glue();
    b_.join(hd, hd2);
    b_.join(tl2, tl);
    while (s_.sym == Sym::Bar) {
      s_.next();
      sequence(hd2, tl2);
      b_.head_merge(hd, hd2);
      b_.tail_merge(tl2, tl);
    }
  }

  static bool starts_factor(Sym s) {
    return s == Sym::Name || s == Sym::Var || s == Sym::LBrak || s == Sym::LBrace ||
           s == Sym::LPar || s == Sym::LTri || s == Sym::LAng;
  }

  void sequence(Node*& hd, Node*& tl) {
    factor(hd, tl);
    while (starts_factor(s_.sym)) {
      Node *hd2, *tl2;
      factor(hd2, tl2);
      b_.join(tl, hd2);
      tl = tl2;
    }
    if (!hd->pred->links.empty()) {
      Node* old = hd;
      hd = b_.glue();
      b_.join(hd, old);
    }
    if (!tl->succ->links.empty()) {
      Node* old = tl;
      tl = b_.glue();
      b_.join(old, tl);
    }
  }

  void factor(Node*& hd, Node*& tl) {
    switch (s_.sym) {
      case Sym::Name: model(hd, tl); break;
      case Sym::Var: variable(hd, tl); break;
      case Sym::LPar:
        s_.next();
        expr(hd, tl);
        if (s_.sym != Sym::RPar) s_.error(") expected");
        s_.next();
        break;
      case Sym::LBrak: {  // [ e ]: a glue node bypassing e
        s_.next();
        Node* etl;
        expr(hd, etl);
        tl = b_.glue();
        b_.join(hd, tl);
        b_.join(etl, tl);
        if (s_.sym != Sym::RBrak) s_.error("] expected");
        s_.next();
        break;
      }
      case Sym::LBrace: {  // { e }: one glue node looping through e
        s_.next();
        Node *ehd, *etl;
        expr(ehd, etl);
        hd = tl = b_.glue();
        b_.join(tl, ehd);
        b_.join(etl, tl);
        if (s_.sym != Sym::RBrace) s_.error("} expected");
        s_.next();
        break;
      }
      case Sym::LAng:  // < e >: e with a link back from its tail
        s_.next();
        expr(hd, tl);
        b_.join(tl, hd);
        if (s_.sym != Sym::RAng) s_.error("> expected");
        s_.next();
        break;
      case Sym::LTri: {
        s_.next();
        Node* saved = b_.chain;
        b_.chain = nullptr;
        expr(hd, tl);
        b_.expand_subnets(&b_.chain);
        Node* p = b_.chain;
        while (p->chain) p = p->chain;
        p->chain = saved;
        b_.make_triloop(hd, tl);
        if (s_.sym != Sym::RTri) s_.error(">> expected");
        s_.next();
        break;
      }
      default: s_.error("Factor expected");
    }
  }

  // name [ "%" (name | "%") ]: the part after % is the external name.
  void model(Node*& hd, Node*& tl) {
    Node* p = b_.create(b_.intern(s_.ident), &b_.chain, kChunk, kChunk);
    hd = tl = p;
    s_.next();
    if (s_.sym == Sym::Percent) {
      s_.next();
      if (s_.sym != Sym::Name && s_.sym != Sym::Percent) s_.error("External name expected");
      p->ext = s_.sym == Sym::Percent ? kNoName : b_.intern(s_.ident);
      s_.next();
    }
  }

  void variable(Node*& hd, Node*& tl) {
    int name = b_.intern(s_.ident);
    if (!b_.defined(name))
      raise(3130, strf("PVariable: Variable %s is undefined (line %d, column %d)",
                       s_.ident.c_str(), s_.sym_line, s_.sym_col));
    Node* p = b_.create(name, &b_.chain, kChunk, kChunk);
    p->ext = b_.kSubNet;
    hd = tl = p;
    s_.next();
  }

  static constexpr int kMaxNesting = 5000;
  Builder& b_;
  Scanner& s_;
  int depth_ = 0;
};

}  // namespace

CompiledGrammar compile_grammar(const std::string& text, const std::string& origin,
                             const GrammarOptions& opt, Reporter* rep) {
  Builder b;
  Scanner s(text, origin);
  s.next();
  Parser parser(b, s);
  Net net = parser.network();
  b.remove_discon(net);
  b.remove_glue(net);
  return b.to_lattice(net, opt.compat, rep);
}

}  // namespace ghtk
