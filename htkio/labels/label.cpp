// Label file text: HTK, TIMIT and ESPS readers and the HTK/ESPS writers,
// following the token rules of HTK's HLabel scanner.
#include "htkio/labels/label.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"

namespace ghtk {

size_t LabelList::max_aux() const {
  size_t n = 0;
  for (const Label& l : labels) n = std::max(n, l.aux_names.size());
  return n;
}

const LabelList& Transcription::first() const {
  if (alternatives.empty()) raise(6570, "GetLabelList: n[1] > numLists[0]");
  return alternatives.front();
}

LabelFormat label_format_from_string(const std::string& name) {
  if (name == "HTK") return LabelFormat::HTK;
  if (name == "TIMIT") return LabelFormat::TIMIT;
  if (name == "ESPS") return LabelFormat::ESPS;
  raise(6572, "LOpen: Illegal label file format [" + name + "]");
}

LabelOptions LabelOptions::from_config(const Config& config) {
  LabelOptions o;
  if (auto s = config.get_string("HLABEL", "SOURCELABEL")) o.source_format = label_format_from_string(*s);
  if (auto s = config.get_string("HLABEL", "TARGETLABEL")) o.target_format = label_format_from_string(*s);
  o.trans_alt = static_cast<int>(config.int_or("HLABEL", "TRANSALT", 0));
  o.trans_lev = static_cast<int>(config.int_or("HLABEL", "TRANSLEV", 0));
  o.strip_triphones = config.bool_or("HLABEL", "STRIPTRIPHONES", false);
  if (auto s = config.get_string("HLABEL", "LABELSQUOTE"); s && !s->empty()) o.label_quote = (*s)[0];
  o.time_scale = config.float_or("HLABEL", "HTKLABELTIMESCALE", 1.0);
  return o;
}

namespace {

// HTK's IsNumeric: starts with a digit or sign, ends with a digit, only
// digits, '.', signs and exponent letters between.
bool is_numeric(const std::string& s) {
  if (s.empty()) return false;
  auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  if (!(digit(s[0]) || s[0] == '+' || s[0] == '-')) return false;
  if (!digit(s.back())) return false;
  for (size_t i = 1; i + 1 < s.size(); ++i) {
    char c = s[i];
    if (!(digit(c) || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')) return false;
  }
  return true;
}


void strip_triphone(std::string& s) {
  size_t minus = s.find('-');
  if (minus != std::string::npos) s.erase(0, minus + 1);
  size_t plus = s.rfind('+');
  if (plus != std::string::npos) s.erase(plus);
}

enum class Sym { Null, Num, Str, Eol, Lev, Comma, Eof };

// One symbol at a time from label text, as HLabel's GetTrSym: HTK mode
// reads quoted strings with escapes and recognises "///" level lines; the
// other formats split words at white space and commas.
class Scanner {
 public:
  Scanner(const std::string& text, const std::string& origin, int first_line, bool htk,
          bool dot_ends, bool strip)
      : t_(text), origin_(origin), line_(first_line), htk_(htk), dot_ends_(dot_ends),
        strip_(strip) {}

  Sym sym = Sym::Null;
  double num = 0.0;
  std::string str;

  void next() {
    num = 0.0;
    str.clear();
    bool sol = sym == Sym::Eol || sym == Sym::Null;
    sym_line_ = line_;
    while (pos_ < t_.size() && (t_[pos_] == ' ' || t_[pos_] == '\t')) {
      sol = false;
      ++pos_;
    }
    if (!htk_ && pos_ < t_.size() && t_[pos_] == ';') {  // comment to end of line
      while (pos_ < t_.size() && t_[pos_] != '\n' && t_[pos_] != '\r') ++pos_;
    }
    if (pos_ >= t_.size()) {
      sym = Sym::Eof;
      return;
    }
    char c = t_[pos_];
    if (c == '\n' || c == '\r') {
      ++pos_;
      if (c == '\r' && pos_ < t_.size() && t_[pos_] == '\n') ++pos_;
      ++line_;
      sym = Sym::Eol;
      return;
    }
    if (c == ',' && !htk_) {
      ++pos_;
      sym = Sym::Comma;
      return;
    }
    if (c == '.' && sol && dot_ends_ && htk_ && pos_ + 1 < t_.size() &&
        (t_[pos_ + 1] == '\n' || t_[pos_ + 1] == '\r')) {
      sym = Sym::Eof;
      pos_ = t_.size();
      return;
    }
    bool quoted = false;
    if (htk_) {
      size_t p = pos_;
      std::optional<std::string> s;
      try {
        s = parse_string(t_, p, &quoted);
      } catch (HtkError& e) {
        throw HtkError(e.code(), e.frames().back().text + " at " + where());
      }
      pos_ = p;
      if (!s) {
        sym = Sym::Eof;
        return;
      }
      str = *s;
      bool eol_next = pos_ >= t_.size() ? false : (t_[pos_] == '\n' || t_[pos_] == '\r');
      if (sol && str == "///" && eol_next) {
        sym = Sym::Lev;
        return;
      }
    } else {  // the first character always belongs to the word, even '\v' or '\f'
      do str += t_[pos_++];
      while (pos_ < t_.size() && str.size() < 255 &&
             !std::isspace(static_cast<unsigned char>(t_[pos_])) && t_[pos_] != ',');
    }
    if (!quoted && is_numeric(str)) {
      num = std::strtod(str.c_str(), nullptr);
      sym = Sym::Num;
      return;
    }
    if (strip_) strip_triphone(str);
    sym = Sym::Str;
  }

  // "line N of origin" for the current symbol.
  std::string where() const { return strf("line %d of %s", sym_line_, origin_.c_str()); }
  [[noreturn]] void fail(int code, const std::string& msg) const {
    raise(code, msg + " (" + where() + ")");
  }

 private:
  const std::string& t_;
  const std::string& origin_;
  size_t pos_ = 0;
  int line_, sym_line_ = 0;
  bool htk_, dot_ends_, strip_;
};

// Times are doubles in HTK and printed with %.0f: round half to even. We
// keep them in 64 bits of 100 ns (29,000 years); a time beyond that is an
// error naming the line (it used to overflow, and the label lost its times).
int64_t to_time(const Scanner& sc, double t, int code) {
  const double r = std::nearbyint(t);
  if (!(r > -9.2e18 && r < 9.2e18)) sc.fail(code, strf("Label time %g out of range", t));
  return static_cast<int64_t>(r);
}

// One HTK label list (LoadHTKList).
LabelList load_htk_list(Scanner& sc, double scale) {
  LabelList ll;
  while (sc.sym == Sym::Num || sc.sym == Sym::Str) {
    Label lab;
    if (sc.sym == Sym::Num) {
      lab.start = to_time(sc, sc.num * scale, 6550);
      sc.next();
      if (sc.sym == Sym::Num) {
        lab.end = to_time(sc, sc.num * scale, 6550);
        // HTK keeps such a label; every tool then measures it wrongly.
        if (lab.end < lab.start)
          sc.fail(6550, strf("LoadHTKList: Label starts at %lld, after its end %lld",
                             static_cast<long long>(lab.start), static_cast<long long>(lab.end)));
        sc.next();
      }
    }
    if (sc.sym != Sym::Str) sc.fail(6550, "LoadHTKList: Label Name Expected");
    lab.name = sc.str;
    sc.next();
    if (sc.sym == Sym::Num) {
      lab.score = sc.num;
      sc.next();
    }
    while (sc.sym != Sym::Eol && sc.sym != Sym::Eof) {
      if (sc.sym != Sym::Str) sc.fail(6550, "LoadHTKList: Aux Label Name Expected");
      if (lab.aux_names.size() + 1 >= 99)
        sc.fail(6570, "ExtendAux: Too many auxiliary fields in label file");
      lab.aux_names.push_back(sc.str);
      sc.next();
      if (sc.sym == Sym::Num) {
        lab.aux_scores.push_back(sc.num);
        sc.next();
      } else {
        lab.aux_scores.push_back(std::nullopt);
      }
    }
    ll.labels.push_back(std::move(lab));
    if (sc.sym != Sym::Eof) sc.next();
  }
  return ll;
}

Transcription load_htk(Scanner& sc, const LabelOptions& o) {
  Transcription t;
  int alt = 0;
  auto keep = [&](LabelList ll) {
    ++alt;
    if (o.trans_alt == 0 || o.trans_alt == alt) t.alternatives.push_back(std::move(ll));
  };
  sc.next();
  if (sc.sym == Sym::Num || sc.sym == Sym::Str) {
    keep(load_htk_list(sc, o.time_scale));
    while (sc.sym == Sym::Lev) {
      sc.next();  // the end of the "///" line (a level line ends with one)
      sc.next();
      keep(load_htk_list(sc, o.time_scale));
    }
  }
  while (sc.sym == Sym::Eol) sc.next();
  if (sc.sym != Sym::Eof) sc.fail(6550, "LoadHTKLabels: Junk at end of HTK transcription");
  return t;
}

// TIMIT: "start-sample end-sample name" at 16 kHz (625 x 100 ns).
Transcription load_timit(Scanner& sc) {
  Transcription t;
  t.alternatives.emplace_back();
  LabelList& ll = t.alternatives.back();
  sc.next();
  while (sc.sym == Sym::Num) {
    Label lab;
    lab.start = to_time(sc, sc.num * 625, 6552);
    sc.next();
    if (sc.sym != Sym::Num) sc.fail(6552, "LoadTIMITLabels: End Time expected in TIMIT Label File");
    lab.end = to_time(sc, sc.num * 625, 6552);
    sc.next();
    if (sc.sym != Sym::Str)
      sc.fail(6552, "LoadTIMITLabels: Label Name expected in TIMIT Label File");
    lab.name = sc.str;
    ll.labels.push_back(std::move(lab));
    sc.next();
    if (sc.sym == Sym::Eol) sc.next();
  }
  return t;
}

// ESPS waves: header up to a "#" line, then "end-time colour name" lines;
// each label starts where the previous one ended.
Transcription load_esps(Scanner& sc) {
  Transcription t;
  t.alternatives.emplace_back();
  LabelList& ll = t.alternatives.back();
  sc.next();
  while (sc.str.empty() || sc.str[0] != '#') {
    sc.next();
    if (sc.sym == Sym::Eof) sc.fail(6553, "LoadESPSLabels: Unexpected EOF in ESPS Waves Label file.");
    if (sc.str == "nfields") {
      sc.next();
      if (sc.sym != Sym::Num) sc.fail(6553, "LoadESPSLabels: Expecting field number");
      if (sc.num != 1) sc.fail(6553, "LoadESPSLabels: Can only read single field label files.");
    }
  }
  double end = 0.0;
  sc.next();
  while (sc.sym != Sym::Num && sc.sym != Sym::Eof) sc.next();
  while (sc.sym == Sym::Num) {
    Label lab;
    double start = end;
    end = sc.num * 1.0e7;
    lab.start = to_time(sc, start, 6553);
    lab.end = to_time(sc, end, 6553);
    sc.next();  // colour
    sc.next();
    if (sc.sym != Sym::Str)
      sc.fail(6553, "LoadESPSLabels: Expecting label string in ESPS Waves Label file.");
    lab.name = sc.str;
    ll.labels.push_back(std::move(lab));
    sc.next();
    if (sc.sym != Sym::Eol)
      sc.fail(6553, "LoadESPSLabels: End-of-line expected in ESPS Waves Label file.");
    sc.next();
  }
  return t;
}

// HTK's FilterLevel: keep level lev (0 = primary) as the primary label;
// a level-lev label spans to the end of the last label before the next one.
void filter_level(Transcription& t, int lev, const std::string& origin) {
  for (LabelList& ll : t.alternatives) {
    if (static_cast<int>(ll.max_aux()) < lev)
      raise(6570, strf("FilterLevel: level %d > max[%d] in %s", lev,
                       static_cast<int>(ll.max_aux()), origin.c_str()));
    if (lev > 0) {
      std::vector<Label> out;
      const auto& in = ll.labels;
      auto has_level = [&](size_t i) {
        return in[i].aux_names.size() >= static_cast<size_t>(lev) && !in[i].aux_names[lev - 1].empty();
      };
      for (size_t i = 0; i < in.size(); ++i) {
        if (!has_level(i)) continue;
        Label l;
        l.start = in[i].start;
        l.name = in[i].aux_names[lev - 1];
        l.score = in[i].aux_scores[lev - 1];
        size_t j = i;
        while (j + 1 < in.size() && !has_level(j + 1)) ++j;
        l.end = in[j].end;
        out.push_back(std::move(l));
      }
      ll.labels = std::move(out);
    }
    for (Label& l : ll.labels) {
      l.aux_names.clear();
      l.aux_scores.clear();
    }
  }
}

// %f of the single-precision value HTK stores.
std::string score_text(const std::optional<double>& s) {
  return strf(" %f", static_cast<double>(static_cast<float>(s.value_or(0.0))));
}
bool nonzero(const std::optional<double>& s) { return s && static_cast<float>(*s) != 0.0f; }

}  // namespace

Transcription parse_label_text(const std::string& text, const std::string& origin,
                               const LabelOptions& o, int first_line, bool dot_ends) {
  bool htk = o.source_format == LabelFormat::HTK;
  Scanner sc(text, origin, first_line, htk, dot_ends, o.strip_triphones);
  Transcription t;
  switch (o.source_format) {
    case LabelFormat::HTK: t = load_htk(sc, o); break;
    case LabelFormat::TIMIT: t = load_timit(sc); break;
    case LabelFormat::ESPS: t = load_esps(sc); break;
  }
  if (o.trans_lev > 0) filter_level(t, o.trans_lev - 1, origin);
  return t;
}

Transcription parse_label_text(const std::string& text, const std::string& origin,
                               LabelFormat format) {
  LabelOptions o;
  o.source_format = format;
  return parse_label_text(text, origin, o);
}

std::string format_label_text(const Transcription& t, const LabelOptions& o) {
  std::string out;
  if (o.target_format == LabelFormat::ESPS) {
    if (t.alternatives.size() > 1)
      raise(6572, "SaveESPSLabels: can't save multiple level transcription.");
    out += "#\n";
    if (!t.alternatives.empty())
      for (const Label& l : t.alternatives[0].labels)
        out += strf("%f 121 %s\n", (static_cast<double>(l.end) + 0.5) * 1e-7, l.name.c_str());
    return out;
  }
  if (o.target_format != LabelFormat::HTK) raise(6572, "LSave: Illegal label file format.");
  char quote = o.label_quote;
  for (size_t i = 0; i < t.alternatives.size(); ++i) {
    const LabelList& ll = t.alternatives[i];
    size_t naux = ll.max_aux();
    std::vector<bool> has_score(naux + 1, false);
    for (const Label& l : ll.labels) {
      if (nonzero(l.score)) has_score[0] = true;
      for (size_t j = 0; j < l.aux_scores.size(); ++j)
        if (nonzero(l.aux_scores[j])) has_score[j + 1] = true;
    }
    for (const Label& l : ll.labels) {
      if (l.start >= 0) {
        out += strf("%.0f ", static_cast<double>(l.start) / o.time_scale);
        if (l.end >= 0) out += strf("%.0f ", static_cast<double>(l.end) / o.time_scale);
      }
      out += rewrite_string(l.name, quote);
      if (has_score[0]) out += score_text(l.score);
      for (size_t j = 0; j < l.aux_names.size(); ++j) {
        if (l.aux_names[j].empty()) continue;
        out += ' ';
        out += rewrite_string(l.aux_names[j], quote);
        if (has_score[j + 1])
          out += score_text(j < l.aux_scores.size() ? l.aux_scores[j] : std::nullopt);
      }
      out += '\n';
    }
    if (i + 1 < t.alternatives.size()) out += "///\n";
  }
  return out;
}

void write_label_file(const std::string& path, const Transcription& t, const LabelOptions& o) {
  std::string text = format_label_text(t, o);
  write_file_atomic(path, text, 6511, "LSave: Unable to create label file");
}

}  // namespace ghtk
