// The bytes of HTK's HMM definition language as HModel writes them: text
// numbers as " %e", binary ones big-endian (or natural order) after
// ':'+symbol keywords. Shared by the MMF writer and the adaptation
// transform writer (hmmdefs/adapt).
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

#include "hmmdefs/mmf/mmf_lexer.h"
#include "hmmdefs/model/lin_xform.h"
#include "htkio/base/strings.h"

namespace ghtk {

class MmfEmitter {
 public:
  MmfEmitter(bool binary, bool natural_order) : bin_(binary), natural_(natural_order) {}
  std::string out;

  void nl() {
    if (!bin_) out += '\n';
  }
  void sym(Sym s) {
    if (bin_) {
      out += ':';
      out += static_cast<char>(s);
    } else {
      out += '<';
      out += sym_name(s);
      out += '>';
    }
  }
  void num(short v) {
    if (!bin_) {
      out += strf(" %d", v);
      return;
    }
    uint16_t u = static_cast<uint16_t>(v);
    char b[2] = {static_cast<char>(u >> 8), static_cast<char>(u & 0xff)};
    if (natural_) std::swap(b[0], b[1]);
    out.append(b, 2);
  }
  void num(float v) {
    if (!bin_) {
      out += strf(" %e", v);
      return;
    }
    uint32_t u;
    std::memcpy(&u, &v, 4);
    word(u);
  }
  void num(int v) {  // transforms' sizes: 4 bytes in binary
    if (!bin_) {
      out += strf(" %d", v);
      return;
    }
    word(static_cast<uint32_t>(v));
  }
  void word(uint32_t u) {
    char b[4] = {static_cast<char>(u >> 24), static_cast<char>(u >> 16), static_cast<char>(u >> 8),
                 static_cast<char>(u)};
    if (natural_) {
      std::swap(b[0], b[3]);
      std::swap(b[1], b[2]);
    }
    out.append(b, 4);
  }
  void floats(const float* v, int n) {
    for (int i = 0; i < n; ++i) num(v[i]);
    nl();
  }
  void macro_header(char type, const std::string& name) {
    out += '~';
    out += type;
    out += ' ';
    out += rewrite_string(name, '"');
    nl();
  }

  // HTK PutLinXForm (inline, never as a ~f macro).
  void lin_xform(const LinXForm& xf);
  bool binary() const { return bin_; }

 protected:
  bool bin_, natural_;
};

}  // namespace ghtk
