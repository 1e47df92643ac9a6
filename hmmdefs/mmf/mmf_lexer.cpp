#include "hmmdefs/mmf/mmf_lexer.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

struct Keyword {
  const char* name;
  Sym sym;
};

// The text spelling of every keyword HTK knows (its symMap), so that a
// keyword we do not support is reported as such, not as a typo.
const Keyword kKeywords[] = {
    {"BEGINHMM", Sym::BeginHmm},   {"USE", Sym::Use},
    {"ENDHMM", Sym::EndHmm},       {"NUMMIXES", Sym::NumMixes},
    {"NUMSTATES", Sym::NumStates}, {"STREAMINFO", Sym::StreamInfo},
    {"VECSIZE", Sym::VecSize},     {"NULLD", Sym::NullD},
    {"POISSOND", Sym::PoissonD},   {"GAMMAD", Sym::GammaD},
    {"RELD", Sym::RelD},           {"GEND", Sym::GenD},
    {"DIAGC", Sym::DiagC},         {"FULLC", Sym::FullC},
    {"XFORMC", Sym::XFormC},       {"STATE", Sym::State},
    {"TMIX", Sym::TMix},           {"MIXTURE", Sym::Mixture},
    {"STREAM", Sym::Stream},       {"SWEIGHTS", Sym::SWeights},
    {"MEAN", Sym::Mean},           {"VARIANCE", Sym::Variance},
    {"INVCOVAR", Sym::InvCovar},   {"XFORM", Sym::XForm},
    {"GCONST", Sym::GConst},       {"DURATION", Sym::Duration},
    {"INVDIAGC", Sym::InvDiagC},   {"TRANSP", Sym::TransP},
    {"DPROB", Sym::DProb},         {"LLTC", Sym::LltC},
    {"LLTCOVAR", Sym::LltCovar},   {"PROJSIZE", Sym::ProjSize},
    {"RCLASS", Sym::RClass},       {"REGTREE", Sym::RegTree},
    {"NODE", Sym::Node},           {"TNODE", Sym::TNode},
    {"HMMSETID", Sym::HmmSetId},   {"PARMKIND", Sym::ParmKindSym},
    {"MACRO", Sym::Macro},         {"EOF", Sym::Eof},
    {"XFORMKIND", Sym::XFormKind}, {"PARENTXFORM", Sym::ParentXForm},
    {"NUMXFORMS", Sym::NumXForms}, {"XFORMSET", Sym::XFormSet},
    {"LINXFORM", Sym::LinXForm},   {"OFFSET", Sym::Offset},
    {"BIAS", Sym::Bias},           {"LOGDET", Sym::LogDet},
    {"BLOCKINFO", Sym::BlockInfo}, {"BLOCK", Sym::Block},
    {"BASECLASS", Sym::BaseClass}, {"CLASS", Sym::Class},
    {"XFORMWGTSET", Sym::XFormWgtSet}, {"CLASSXFORM", Sym::ClassXForm},
    {"MMFIDMASK", Sym::MmfIdMask}, {"PARAMETERS", Sym::Parameters},
    {"NUMCLASSES", Sym::NumClasses}, {"ADAPTKIND", Sym::AdaptKind},
    {"PREQUAL", Sym::PreQual},     {"INPUTXFORM", Sym::InputXForm},
};

constexpr int kMaxSymLen = 39;  // HTK MAXSYMLEN - 1
const char kMacroTypes[] = "smuxdcrabgfyjvitwho";

}  // namespace

const char* sym_name(Sym s) {
  for (const auto& k : kKeywords)
    if (k.sym == s) return k.name;
  return "";
}

std::string MmfSource::position() const {
  size_t end = pos_ < data_.size() ? pos_ : data_.size();
  int line = 1, col = 0;
  for (size_t i = 0; i <= end && i < data_.size(); ++i) {
    if (data_[i] == '\n') {
      ++line;
      col = 0;
    } else {
      ++col;
    }
  }
  return strf("line %d/col %d/char %zu in %s", line, col, end, name_.c_str());
}

void MmfSource::error(const std::string& message) const {
  raise(7050, "HMError: " + message + " at " + position());
}

Token MmfSource::get_token() {
  Token tok;
  int c;
  while ((c = get()) >= 0 && std::isspace(c)) {
  }
  if (c != '<' && c != ':' && c != '~' && c != '.' && c != '#') {
    if (c < 0) {
      tok.sym = Sym::Eof;
      return tok;
    }
    error("GetToken: Symbol expected");
  }
  if (c == '~') {
    c = get();
    c = c < 0 ? c : std::tolower(c);
    if (c <= 0 || !std::strchr(kMacroTypes, c)) error("GetToken: Illegal macro type");
    tok.sym = Sym::Macro;
    tok.macro_type = static_cast<char>(c);
    return tok;
  }
  std::string buf;
  if (c == '#') {  // V1 MMF header "#!MMF!#" starts a model
    while ((c = get()) != '#' && c >= 0 && static_cast<int>(buf.size()) < kMaxSymLen) buf += static_cast<char>(c);
    if (buf != "!MMF!") error("GetToken: expecting V1 style MMF header #!MMF!#");
    tok.sym = Sym::Macro;
    tok.macro_type = 'h';
    return tok;
  }
  if (c == '.') {  // V1 separator: another model follows, or the end
    while ((c = get()) >= 0 && std::isspace(c)) {
    }
    if (c < 0) {
      tok.sym = Sym::Eof;
      return tok;
    }
    unget();
    tok.sym = Sym::Macro;
    tok.macro_type = 'h';
    return tok;
  }
  if (c == '<') {
    while ((c = get()) != '>' && c >= 0 && static_cast<int>(buf.size()) < kMaxSymLen)
      buf += static_cast<char>(std::toupper(c));
    if (c != '>') error("GetToken: > missing in symbol");
    for (const auto& k : kKeywords)
      if (buf == k.name) {
        tok.sym = k.sym;
        return tok;
      }
  } else {  // ':' then the symbol's byte
    tok.binary = true;
    c = get();
    if (c >= 0 && c < static_cast<int>(Sym::ParmKindSym)) {
      tok.sym = static_cast<Sym>(c);
      return tok;
    }
  }
  // Not a keyword: a parameter kind such as <USER_D_A>, or an error.
  ParmKind k = ANON;
  try {
    if (!buf.empty()) k = kind_from_string(buf);
  } catch (const HtkError&) {
    k = ANON;
  }
  if (base_kind(k) == ANON) error("GetToken: Unknown symbol " + buf);
  tok.sym = Sym::ParmKindSym;
  tok.pkind = k;
  return tok;
}

bool MmfSource::read_string(std::string& s) {
  // Positions are relative to data_, which parse_string reads directly.
  if (pos_ >= data_.size()) return false;
  size_t p = pos_;
  std::optional<std::string> r;
  try {
    r = parse_string(data_, p);
  } catch (const HtkError&) {
    error("ReadString: File end within quoted string");
  }
  if (!r) return false;
  pos_ = p;
  s = *r;
  return true;
}

bool MmfSource::read_short(short& v, bool binary) {
  if (binary) {
    if (pos_ + 2 > data_.size()) return false;
    unsigned char b0 = data_[pos_], b1 = data_[pos_ + 1];
    pos_ += 2;
    uint16_t u = natural_ ? static_cast<uint16_t>(b0 | (b1 << 8)) : static_cast<uint16_t>((b0 << 8) | b1);
    v = static_cast<short>(u);
    return true;
  }
  long x = 0;
  if (!read_long(x)) return false;
  v = static_cast<short>(x);  // scanf's %d into an int, then stored as short
  return true;
}

bool MmfSource::read_u32(uint32_t& u) {
  if (pos_ + 4 > data_.size()) return false;
  const unsigned char* b = reinterpret_cast<const unsigned char*>(data_.data() + pos_);
  pos_ += 4;
  u = natural_ ? (uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24)
               : (uint32_t(b[0]) << 24 | uint32_t(b[1]) << 16 | uint32_t(b[2]) << 8 | uint32_t(b[3]));
  return true;
}

bool MmfSource::read_long(long& v) {
  if (pos_ >= data_.size()) return false;
  const char* start = data_.c_str() + pos_;
  char* end = nullptr;
  v = std::strtol(start, &end, 10);
  if (end == start) return false;
  pos_ += end - start;
  return true;
}

bool MmfSource::read_int(int& v, bool binary) {
  uint32_t u = 0;
  long x = 0;
  if (binary ? !read_u32(u) : !read_long(x)) return false;
  v = binary ? static_cast<int>(u) : static_cast<int>(x);
  return true;
}

bool MmfSource::read_float(float& v, bool binary) {
  if (binary) {
    uint32_t u = 0;
    if (!read_u32(u)) return false;
    std::memcpy(&v, &u, 4);
    return true;
  }
  if (pos_ >= data_.size()) return false;
  const char* start = data_.c_str() + pos_;
  char* end = nullptr;
  v = std::strtof(start, &end);  // what scanf's %e does for a float
  if (end == start) return false;
  pos_ += end - start;
  return true;
}

bool MmfSource::read_floats(float* v, int n, bool binary) {
  for (int i = 0; i < n; ++i)
    if (!read_float(v[i], binary)) return false;
  return true;
}

}  // namespace ghtk
