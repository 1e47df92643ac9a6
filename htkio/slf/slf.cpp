#include "htkio/slf/slf.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <numeric>
#include <set>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"

namespace ghtk {

int Lattice::start_node() const {
  std::vector<bool> has_pred(nodes.size(), false);
  for (const auto& l : links) has_pred[l.end] = true;
  for (size_t i = 0; i < nodes.size(); ++i)
    if (!has_pred[i]) return static_cast<int>(i);
  return -1;
}

int Lattice::end_node() const {
  std::vector<bool> has_succ(nodes.size(), false);
  for (const auto& l : links) has_succ[l.start] = true;
  for (size_t i = 0; i < nodes.size(); ++i)
    if (!has_succ[i]) return static_cast<int>(i);
  return -1;
}

const Lattice* Lattice::find_sublattice(const std::string& name) const {
  for (const auto& s : sublattices)
    if (s.sublat_name == name) return &s;
  return nullptr;
}

std::string slf_escape(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    // A space is escaped too (HTK writes it bare, which no reader can
    // read back; both HTK's reader and ours take "\ " as a space).
    if (c == '\\' || c == ' ' || (i == 0 && (c == '"' || c == '\''))) {
      out += '\\';
      out += static_cast<char>(c);
    } else if (std::isprint(c)) {
      out += static_cast<char>(c);
    } else {
      out += strf("\\%c%c%c", '0' + (c / 64) % 8, '0' + (c / 8) % 8, '0' + c % 8);
    }
  }
  return out;
}

namespace {

// ---------------------------------------------------------------- reading

// A cursor over the text with HTK's field syntax: NAME=value or NAME~binary.
class FieldReader {
 public:
  FieldReader(const std::string& text, const std::string& origin)
      : text_(text), origin_(origin) {}

  enum Kind { kEnd, kNewline, kDot, kName };

  // GetNextFieldName: skips blanks; '#' starts a comment to end of line.
  Kind next(std::string& name, char& del) {
    while (pos_ < text_.size() && text_[pos_] != '\n' &&
           std::isspace(static_cast<unsigned char>(text_[pos_])))
      ++pos_;
    if (pos_ >= text_.size()) return kEnd;
    char c = text_[pos_];
    if (c == '\n') {
      ++pos_;
      ++line_;
      return kNewline;
    }
    if (c == '.') {
      ++pos_;
      return kDot;
    }
    if (!std::isalnum(static_cast<unsigned char>(c))) {
      if (c != '#') fail(8250, "Field name expected");
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      if (pos_ < text_.size()) {
        ++pos_;
        ++line_;
      }
      return kNewline;
    }
    name.clear();
    while (pos_ < text_.size() && std::isalnum(static_cast<unsigned char>(text_[pos_])))
      name += text_[pos_++];
    if (pos_ >= text_.size()) fail(8250, "End of file whilst reading field name");
    del = text_[pos_];
    if (del != '=' && del != '~')
      fail(8250, strf("Field delimiter expected after %s", name.c_str()));
    ++pos_;
    return kName;
  }

  // GetFieldValue: a string in HTK quoting, immediately after the '='.
  std::string value(bool* quoted = nullptr) {
    if (pos_ >= text_.size() || std::isspace(static_cast<unsigned char>(text_[pos_])))
      fail(8250, "Field value expected");
    try {
      auto s = parse_string(text_, pos_, quoted);
      return s ? *s : std::string();
    } catch (const HtkError& e) {
      fail(8250, std::string("bad field value (") + e.what() + ")");
    }
  }

  long integer(char field, char del) {
    if (del == '~') return static_cast<int32_t>(binary32(field));
    bool quoted = false;
    std::string v = value(&quoted);
    double d = 0;
    int kind = quoted ? 0 : number_kind(v, d);
    if (kind != 1) fail(8250, strf("%c field expects integer value (%s)", field, v.c_str()));
    if (d < INT32_MIN || d > INT32_MAX)
      fail(8250, strf("%c field value out of range (%s)", field, v.c_str()));
    return static_cast<long>(d);
  }

  double real(char field, char del) {
    if (del == '~') {
      uint32_t u = binary32(field);
      float f;
      std::memcpy(&f, &u, 4);
      return f;
    }
    bool quoted = false;
    std::string v = value(&quoted);
    double d = 0;
    if (quoted || number_kind(v, d) == 0)
      fail(8250, strf("%c field expects numeric value (%s)", field, v.c_str()));
    return d;
  }

  size_t bytes_left() const { return text_.size() - pos_; }

  // Skips the value of a field we do not use.
  void skip(char del) {
    if (del == '~') pos_ = std::min(text_.size(), pos_ + 4);
    else value();
  }

  [[noreturn]] void fail(int code, const std::string& msg) const { fail_at(line_, code, msg); }
  // For errors found after a line was read: name the line it started on.
  [[noreturn]] void fail_at(int line, int code, const std::string& msg) const {
    raise(code, strf("ReadLattice: %s in %s, line %d", msg.c_str(), origin_.c_str(), line));
  }
  int line() const { return line_; }

 private:
  // HTK's ParseNumber: 0 = not a number, 1 = integer, 2 = float ('.').
  static int number_kind(const std::string& s, double& out) {
    if (s.empty()) return 0;
    bool lead = std::isdigit(static_cast<unsigned char>(s[0])) ||
                ((s[0] == '-' || s[0] == '+') && s.size() > 1 &&
                 std::isdigit(static_cast<unsigned char>(s[1])));
    if (!lead) return 0;
    out = std::strtod(s.c_str(), nullptr);
    return s.find('.') == std::string::npos ? 1 : 2;
  }

  uint32_t binary32(char field) {
    if (pos_ + 4 > text_.size()) fail(8250, strf("Could not read binary %c field", field));
    uint32_t u = 0;
    for (int i = 0; i < 4; ++i) u = (u << 8) | static_cast<unsigned char>(text_[pos_++]);
    return u;
  }

  const std::string& text_;
  std::string origin_;
  size_t pos_ = 0;
  int line_ = 1;
};

double from_base(double base, double v) {
  if (base == 0.0) return std::log(v);
  if (base == 1.0) return v;
  return v * std::log(base);
}

double to_base(double base, double v) {
  if (base == 0.0) return std::exp(v);
  if (base == 1.0) return v;
  return v / std::log(base);
}

// Reads one level (HTK's ReadOneLattice): the header, then the node (I=)
// and arc (J=) lines, then the start/end checks. `known` holds the
// sub-lattices read so far, which L= fields may name.
class LevelReader {
 public:
  LevelReader(FieldReader& in, const std::vector<Lattice>& known) : in_(in), known_(known) {}

  Lattice read() {
    read_header();
    FieldReader::Kind k;
    while ((k = in_.next(name_, del_)) != FieldReader::kEnd && k != FieldReader::kDot) {
      if (k == FieldReader::kNewline) continue;
      if (name_ == "I") {
        read_node();
      } else if (name_ == "J") {
        read_arc();
      } else {  // unknown line type: skip the whole line
        in_.skip(del_);
        while (in_.next(name_, del_) == FieldReader::kName) in_.skip(del_);
      }
    }
    if (links_left_ != 0 || (nodes_left_ != 0 && nodes_left_ != nn_))
      in_.fail(8250, strf("%ld Arcs unseen and %ld Nodes unseen", links_left_, nodes_left_));
    check_start_and_end();
    return std::move(lat_);
  }

 private:
  // Up to the end of the line on which both N and L are known.
  void read_header() {
    FieldReader::Kind k;
    while ((k = in_.next(name_, del_)) != FieldReader::kEnd) {
      if (k == FieldReader::kNewline) {
        if (nn_ != 0 && na_ != 0) break;
        continue;
      }
      if (k == FieldReader::kDot) in_.fail(8250, "Field name expected");
      read_header_field();
    }
    if (k == FieldReader::kEnd) in_.fail(8250, "Premature end of lattice file before header");
    if (lat_.base < 0) in_.fail(8251, "Illegal log base in lattice");
    if (nn_ < 0 || na_ < 0) in_.fail(8250, "Negative node or link count");
    // Counts are checked against what the rest of the file can hold before
    // anything is allocated for them: an arc is a line of at least
    // "J=0 S=0 E=0" (or 18 bytes in binary), and a lattice with one start
    // and one end has no more nodes than arcs + 1.
    const size_t left = in_.bytes_left();
    if (static_cast<size_t>(na_) > left / 8 + 1 || static_cast<size_t>(nn_) > static_cast<size_t>(na_) + 1 + left)
      in_.fail(8250, strf("N=%ld nodes and L=%ld arcs cannot be held in the %zu bytes left", nn_,
                          na_, left));
    lat_.nodes.assign(nn_, SlfNode());
    lat_.links.assign(na_, SlfLink());
    node_seen_.assign(nn_, false);
    link_seen_.assign(na_, false);
    nodes_left_ = nn_;
    links_left_ = na_;
  }

  void read_header_field() {
    const std::string& n = name_;
    if (n == "N") nn_ = in_.integer('N', del_);
    else if (n == "L") na_ = in_.integer('L', del_);
    else if (n == "VERSION") lat_.version = in_.value();
    else if (n == "UTTERANCE") lat_.utterance = in_.value();
    else if (n == "SUBLAT") lat_.sublat_name = in_.value();
    else if (n == "vocab") lat_.vocab = in_.value();
    else if (n == "hmms") lat_.hmms = in_.value();
    else if (n == "lmname") lat_.lmname = in_.value();
    else if (n == "wdpenalty") lat_.wdpenalty = in_.real('p', del_);
    else if (n == "lmscale") lat_.lmscale = in_.real('s', del_);
    else if (n == "prscale") lat_.prscale = in_.real('s', del_);
    else if (n == "acscale") lat_.acscale = in_.real('a', del_);
    else if (n == "base") lat_.base = in_.real('b', del_);
    else if (n == "tscale") lat_.tscale = in_.real('t', del_);
    else in_.skip(del_);
  }

  void read_node() {
    long n = in_.integer('I', del_);
    if (n < 0 || n >= nn_) in_.fail(8251, strf("Lattice does not contain node %ld", n));
    if (node_seen_[n]) in_.fail(8251, strf("Duplicate info for node %ld", n));
    SlfNode& node = lat_.nodes[n];
    while (in_.next(name_, del_) == FieldReader::kName) {
      switch (name_[0]) {
        case 't':
          node.time = in_.real('t', del_) * lat_.tscale;
          lat_.has_times = true;
          break;
        case 'W':
          node.word = in_.value();
          node.sublat.reset();
          break;
        case 's':
          node.tag = in_.value();
          lat_.has_tags = true;
          break;
        case 'L':
          node.sublat = sublattice_name(in_.value());
          break;
        case 'v':
          node.variant = static_cast<int>(in_.integer('v', del_));
          lat_.has_variants = true;
          break;
        default:
          in_.skip(del_);
      }
    }
    if (node.sublat || node.word != "!NULL") words_on_links_ = false;
    node_seen_[n] = true;
    --nodes_left_;
  }

  // An L= name: one of the sub-lattices read before this one.
  std::string sublattice_name(const std::string& sub) const {
    if (sub == lat_.sublat_name && !sub.empty())
      in_.fail(8253, strf("Circular sub-lattice reference to %s", sub.c_str()));
    if (std::none_of(known_.begin(), known_.end(),
                     [&](const Lattice& l) { return l.sublat_name == sub; }))
      in_.fail(8253, strf("SUBLAT %s not found", sub.c_str()));
    return sub;
  }

  void read_arc() {
    const int item_line = in_.line();
    long n = in_.integer('J', del_);
    if (n < 0 || n >= na_) in_.fail(8251, strf("Lattice does not contain arc %ld", n));
    if (link_seen_[n]) in_.fail(8251, strf("Duplicate info for arc %ld", n));
    SlfLink& link = lat_.links[n];
    long s = -1, e = -1;
    int v = -1;
    std::optional<std::string> word;
    while (in_.next(name_, del_) == FieldReader::kName) {
      switch (name_[0]) {
        case 'S': s = node_number('S', "start"); break;
        case 'E': e = node_number('E', "end"); break;
        case 'W': word = in_.value(); break;
        case 'v':
          v = static_cast<int>(in_.integer('v', del_));
          lat_.has_variants = true;
          break;
        case 'a':
          link.acoustic = from_base(lat_.base, in_.real('a', del_));
          lat_.has_acoustic = true;
          break;
        case 'l':
          link.lm = from_base(lat_.base, in_.real('l', del_));
          lat_.has_lm = true;
          break;
        case 'r':
          link.pron = from_base(lat_.base, in_.real('r', del_));
          lat_.has_pron = true;
          break;
        case 'd':
          link.align = in_.value();
          lat_.has_align = true;
          break;
        default:
          in_.skip(del_);
      }
    }
    if (s < 0 || e < 0 || (!word && words_on_links_))
      in_.fail_at(item_line, 8250, strf("Need to know S,E [and W] for arc %ld", n));
    link.start = static_cast<int>(s);
    link.end = static_cast<int>(e);
    // Words on arcs (HTK's HLAT_ALABS) name the arc's end node.
    SlfNode& end = lat_.nodes[e];
    if (words_on_links_ && end.is_null()) {
      end.word = *word;
      end.variant = v;
    }
    if (word && end.word != *word)
      in_.fail_at(item_line, 8251,
                  strf("Lattice arc (%ld) W field (%s) different from node (%s)", n,
                       word->c_str(), end.word.c_str()));
    link_seen_[n] = true;
    --links_left_;
  }

  long node_number(char field, const char* which) {
    const long x = in_.integer(field, del_);
    if (x < 0 || x >= nn_) in_.fail(8251, strf("Lattice does not contain %s node %ld", which, x));
    return x;
  }

  void check_start_and_end() const {
    std::vector<int> npred(nn_, 0), nsucc(nn_, 0);
    for (const auto& l : lat_.links) {
      ++nsucc[l.start];
      ++npred[l.end];
    }
    long starts = std::count(npred.begin(), npred.end(), 0);
    long ends = std::count(nsucc.begin(), nsucc.end(), 0);
    if (starts != 1) in_.fail(8252, strf("Lattice has %ld start nodes", starts));
    if (ends != 1) in_.fail(8252, strf("Lattice has %ld end nodes", ends));
  }

  FieldReader& in_;
  const std::vector<Lattice>& known_;
  Lattice lat_;
  std::string name_;
  char del_ = '=';
  long nn_ = 0, na_ = 0;                    // N=, L=
  std::vector<bool> node_seen_, link_seen_;
  long nodes_left_ = 0, links_left_ = 0;
  bool words_on_links_ = true;  // HTK's HLAT_ALABS: no node has named a word yet
};

Lattice read_one(FieldReader& in, const std::vector<Lattice>& known) {
  return LevelReader(in, known).read();
}

// ---------------------------------------------------------------- writing

void put_int(std::string& out, char field, long v, bool bin, const char* form) {
  out += field;
  if (bin) {
    out += '~';
    uint32_t u = static_cast<uint32_t>(static_cast<int32_t>(v));
    for (int i = 3; i >= 0; --i) out += static_cast<char>((u >> (8 * i)) & 0xff);
  } else {
    out += '=';
    out += strf(form, static_cast<int>(v));
  }
  out += ' ';
}

void put_float(std::string& out, char field, double v, bool bin, const char* form) {
  out += field;
  if (bin) {
    out += '~';
    float f = static_cast<float>(v);
    uint32_t u;
    std::memcpy(&u, &f, 4);
    for (int i = 3; i >= 0; --i) out += static_cast<char>((u >> (8 * i)) & 0xff);
  } else {
    out += '=';
    out += strf(form, static_cast<float>(v));
  }
  out += ' ';
}

void put_node_word(std::string& out, const SlfNode& n, const SlfWriteOptions& opt) {
  if (n.sublat) {
    out += strf("L=%-19s ", slf_escape(*n.sublat).c_str());
  } else if (n.no_word) {
    out += strf("W=%-19s ", "!NULL");
  } else {
    out += strf("W=%-19s ", slf_escape(n.word).c_str());
    if (opt.variants && n.variant >= 0) put_int(out, 'v', n.variant, opt.binary, "%-2d");
    if (opt.tags && n.tag) out += strf("s=%-19s ", slf_escape(*n.tag).c_str());
  }
}

// WriteOneLattice: nodes (sorted by time), then links (by end, then start).
void write_one(std::string& out, const Lattice& lat, const SlfWriteOptions& opt,
               bool with_sublat_header) {
  if (with_sublat_header) out += "SUBLAT=" + lat.sublat_name + "\n";
  out += strf("N=%-4d L=%-5d\n", static_cast<int>(lat.nodes.size()),
              static_cast<int>(lat.links.size()));
  const size_t nn = lat.nodes.size(), na = lat.links.size();
  std::vector<int> order(nn), rank(nn);
  std::iota(order.begin(), order.end(), 0);
  auto t = [&](int i) { return lat.nodes[i].time < 0 ? 0.0 : lat.nodes[i].time; };
  if (opt.sort) std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return t(a) < t(b); });
  for (size_t i = 0; i < nn; ++i) rank[order[i]] = static_cast<int>(i);
  const bool node_lines = opt.times || !opt.words_on_links;
  for (size_t i = 0; i < nn && node_lines; ++i) {
    const SlfNode& n = lat.nodes[order[i]];
    put_int(out, 'I', static_cast<long>(i), opt.binary, "%-4d");
    if (opt.times) put_float(out, 't', t(order[i]) / lat.tscale, opt.binary, "%-5.2f");
    if (!opt.words_on_links) put_node_word(out, n, opt);
    out += '\n';
  }
  std::vector<int> lorder(na);
  std::iota(lorder.begin(), lorder.end(), 0);
  if (opt.sort)
    std::stable_sort(lorder.begin(), lorder.end(), [&](int a, int b) {
      const SlfLink &x = lat.links[a], &y = lat.links[b];
      if (rank[x.end] != rank[y.end]) return rank[x.end] < rank[y.end];
      return rank[x.start] < rank[y.start];
    });
  // HTK writes l= scaled by lmscale plus wdpenalty when the lattice has no
  // LM name and then drops the scale from the header; we write the scale in
  // the header instead and l= unscaled, so a round trip keeps the numbers
  // (identical to HTK for the usual lmscale=1, wdpenalty=0).
  for (size_t i = 0; i < na; ++i) {
    const SlfLink& l = lat.links[lorder[i]];
    put_int(out, 'J', static_cast<long>(i), opt.binary, "%-5d");
    put_int(out, 'S', rank[l.start], opt.binary, "%-4d");
    put_int(out, 'E', rank[l.end], opt.binary, "%-4d");
    if (opt.words_on_links) {
      const SlfNode& e = lat.nodes[l.end];
      out += strf("W=%-19s ", e.no_word ? "!NULL" : slf_escape(e.word).c_str());
      if (opt.variants && e.variant >= 0) put_int(out, 'v', e.variant, opt.binary, "%-2d");
    }
    if (opt.acoustic) put_float(out, 'a', to_base(lat.base, l.acoustic), opt.binary, "%-9.2f");
    if (opt.lm) {
      if (lat.lmname.empty())  // "+ 0.0" as HTK's "+ wdpenalty": no "-0.00"
        put_float(out, 'l', to_base(lat.base, l.lm + 0.0), opt.binary, "%-8.2f");
      else
        put_float(out, 'l', to_base(lat.base, l.lm), opt.binary, "%-7.3f");
    }
    if (opt.pron) put_float(out, 'r', to_base(lat.base, l.pron), opt.binary, "%-6.2f");
    if (opt.align && !l.align.empty()) out += "d=" + l.align;
    out += '\n';
  }
  if (with_sublat_header) out += ".\n\n";
}

// Sub-lattices referred to by lat's nodes, in HTK's list order (most
// recently first referred first).
std::vector<std::string> references(const Lattice& lat) {
  std::vector<std::string> refs;
  for (const auto& n : lat.nodes)
    if (n.sublat && std::find(refs.begin(), refs.end(), *n.sublat) == refs.end())
      refs.push_back(*n.sublat);
  std::reverse(refs.begin(), refs.end());
  return refs;
}

// SubLatList: every sub-lattice after the ones it uses.
void sublat_order(const Lattice& top, const Lattice& lat, std::vector<const Lattice*>& out,
                  std::set<std::string>& added, int depth) {
  if (depth > 32) raise(8253, "WriteLattice: sub-lattice nesting too deep (recursive?)");
  auto refs = references(lat);
  for (const auto& r : refs) {
    const Lattice* s = top.find_sublattice(r);
    if (!s) raise(8253, strf("WriteLattice: sub-lattice %s not defined", r.c_str()));
    if (!added.count(r)) sublat_order(top, *s, out, added, depth + 1);
  }
  for (const auto& r : refs)
    if (added.insert(r).second) out.push_back(top.find_sublattice(r));
}

}  // namespace

Lattice parse_slf(const std::string& text, const std::string& origin) {
  FieldReader in(text, origin);
  std::vector<Lattice> subs;
  while (true) {
    Lattice lat = read_one(in, subs);
    if (lat.sublat_name.empty()) {
      lat.sublattices = std::move(subs);
      return lat;
    }
    if (std::any_of(subs.begin(), subs.end(),
                    [&](const Lattice& l) { return l.sublat_name == lat.sublat_name; }))
      in.fail(8253, strf("All sub-lattices must have unique names (%s)", lat.sublat_name.c_str()));
    subs.push_back(std::move(lat));
  }
}

Lattice read_slf(const std::string& path) {
  return parse_slf(read_file(path, 8250, "ReadLattice"), path);
}

std::string format_slf(const Lattice& lat, const SlfWriteOptions& opt) {
  std::string out = "VERSION=" + (lat.version.empty() ? std::string("1.0") : lat.version) + "\n";
  if (!lat.utterance.empty()) out += "UTTERANCE=" + lat.utterance + "\n";
  if (!lat.lmname.empty())
    out += strf("lmname=%s\nlmscale=%-6.2f wdpenalty=%-6.2f\n", lat.lmname.c_str(), lat.lmscale,
                lat.wdpenalty);
  else if (lat.lmscale != 1.0 || lat.wdpenalty != 0.0)
    out += strf("lmscale=%-6.2f wdpenalty=%-6.2f\n", lat.lmscale, lat.wdpenalty);
  if (opt.pron) out += strf("prscale=%-6.2f\n", lat.prscale);
  if (opt.acoustic) out += strf("acscale=%-6.2f\n", lat.acscale);
  if (!lat.vocab.empty()) out += "vocab=" + lat.vocab + "\n";
  if (!lat.hmms.empty()) out += "hmms=" + lat.hmms + "\n";
  if (lat.base != 1.0) out += strf("base=%f\n", lat.base);
  if (lat.tscale != 1.0) out += strf("tscale=%f\n", lat.tscale);
  std::vector<const Lattice*> order;
  std::set<std::string> added;
  sublat_order(lat, lat, order, added, 1);
  for (const Lattice* s : order) write_one(out, *s, opt, true);
  write_one(out, lat, opt, false);
  return out;
}

void write_slf(const std::string& path, const Lattice& lat, const SlfWriteOptions& opt, int code) {
  write_file_atomic(path, format_slf(lat, opt), code, "SaveLattice : Cannot create new lattice file ");
}

}  // namespace ghtk
