#include "htkio/dict/dict_word_edit.h"

#include <algorithm>
#include <cctype>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

constexpr size_t kMaxPhones = 256;
constexpr size_t kMaxProns = 400;
using Phones = std::vector<std::string>;

bool in_list(const std::string& id, const Phones& list, size_t from = 0) {
  return std::find(list.begin() + std::min(from, list.size()), list.end(), id) != list.end();
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

template <class F>
void each_pron(DictWord& w, F f) {
  for (DictPron& p : w.prons) f(p.phones);
}

// DS: the loop moves on after a removal, so of two neighbours from the
// source the second stays, as in HTK.
int delete_source(DictWord& w, const Phones& a, Reporter& rep) {
  if (w.prons.size() < 2 || a.empty()) return 0;
  int del = 0;
  for (size_t i = 0; i < w.prons.size(); ++i) {
    if (w.prons[i].source != a[0]) continue;
    if (rep.tracing(kDictSourceDel))
      rep.printf("Removing pron %s from word %s\n", a[0].c_str(), w.word.c_str());
    w.prons.erase(w.prons.begin() + i);
    ++del;
  }
  return del;
}

// DD: the first pronunciation whose phones start with a[1..] (a shorter
// pronunciation matches as far as it goes).
void delete_def(DictWord& w, const Phones& a, Reporter& rep) {
  if (w.word != a[0]) return;
  std::string all;
  for (const auto& s : a) all += " " + s;
  for (size_t i = 0; i < w.prons.size(); ++i) {
    const Phones& ph = w.prons[i].phones;
    bool found = true;
    for (size_t j = 1, k = 1; k < a.size() && j < ph.size(); ++j, ++k)
      if (ph[j] != a[k]) {
        found = false;
        break;
      }
    if (!found) continue;
    if (rep.tracing(kDictWordDel)) rep.printf("      deleting definition %s\n", all.c_str());
    w.prons.erase(w.prons.begin() + i);
    return;
  }
  rep.warning(1431, "DelDefOp: pron " + all + " not found");
}

void function_word(DictWord& w, const Phones& a) {
  if (!in_list(w.word, a)) return;
  each_pron(w, [&](Phones& p) {
    for (size_t j = 1; j + 1 < p.size(); ++j) p[j] = w.word + "." + p[j];
  });
}

void replace_word(DictWord& w, const Phones& a) {
  if (!in_list(w.word, a, 1)) return;
  if (w.word == w.outsym) w.outsym = a[0];
  w.word = a[0];
}

// CR X A Y B: "*" is any phone, a DC name any phone of its set.
void context_replace(Phones& p, const Phones& a, const DictScript& s) {
  const Phones* lset = s.context(a[1]);
  const Phones* rset = s.context(a[3]);
  auto matches = [](const std::string& ph, const std::string& ctx, const Phones* set) {
    return set ? in_list(ph, *set, 1) : (ctx == "*" || ctx == ph);
  };
  for (size_t i = 1; i + 1 < p.size(); ++i)
    if (p[i] == a[2] && matches(p[i - 1], a[1], lset) && matches(p[i + 1], a[3], rset))
      p[i] = a[0];
}

void merge_phones(Phones& p, const Phones& a) {
  const size_t n = a.size() - 1;
  if (n == 0) return;  // HTK loops without end on "MP X"
  for (size_t i = 0; i + n <= p.size(); ++i)
    if (std::equal(a.begin() + 1, a.end(), p.begin() + i)) {
      p[i] = a[0];
      p.erase(p.begin() + i + 1, p.begin() + i + n);
    }
}

void split_phone(Phones& p, const Phones& a) {
  if (a.size() < 2) return;  // HTK's loop on "SP X" corrupts the pronunciation
  for (size_t i = 0; i < p.size();) {
    if (p[i] != a[0]) {
      ++i;
      continue;
    }
    if (p.size() + a.size() - 2 > kMaxPhones) raise(1430, "SplitPhon: Too many phones to split");
    p.erase(p.begin() + i);
    p.insert(p.begin() + i, a.begin() + 1, a.end());
    i += a.size() - 1;
  }
}

void append_phone(DictPron& p, const std::string& id, const std::string& bnd) {
  if (p.phones.size() == kMaxPhones) raise(1430, "AppendPhone: MAXPHONES exceeded");
  p.phones.back() = id;
  p.phones.push_back(bnd);
}

// AS A B ...: A ends each pronunciation; a copy of it for each of B ...
// (added at the end, last pronunciation's copies first).
void append_silences(DictWord& w, const Phones& a, const std::string& bnd) {
  for (size_t j = w.prons.size(); j-- > 0;) {
    for (size_t k = 1; k < a.size(); ++k) {
      if (w.prons.size() == kMaxProns) raise(1430, "DuplicatePron: MAXPRONS exceeded");
      w.prons.push_back(w.prons[j]);
      append_phone(w.prons.back(), a[k], bnd);
    }
    append_phone(w.prons[j], a[0], bnd);
  }
}

std::string tri_id(const std::string* l, const std::string& c, const std::string* r,
                   const std::string& bnd) {
  std::string s = l && *l != bnd && c != bnd ? *l + "-" + c : c;
  if (r && *r != bnd && c != bnd) s += "+" + *r;
  return s;
}

// LC/RC/TC: each phone takes its neighbours (the boundary takes none);
// st/en stand beside the first and last phones (nullptr: none).
void triphonise(Phones& p, bool left, bool right, const std::string* st, const std::string* en,
                const std::string& bnd) {
  const size_t n = p.size();
  if (n <= 2) raise(1430, "TriPhon: cant add context to null phone");
  const Phones orig = p;
  for (size_t i = 1; i + 1 < n; ++i) {
    const std::string* l = !left ? nullptr : i == 1 ? st : &orig[i - 1];
    const std::string* r = !right ? nullptr : i + 2 == n ? en : &orig[i + 1];
    p[i] = tri_id(l, orig[i], r, bnd);
  }
}

void context_op(DictWord& w, const DictCmd& c, const std::string& bnd) {
  const std::string* x = c.args.empty() ? nullptr : &c.args[0];
  const std::string* y = c.args.size() == 2 ? &c.args[1] : x;
  const bool left = c.op != DictOp::RC, right = c.op != DictOp::LC;
  const std::string* st = c.op == DictOp::TC ? x : (c.args.size() == 1 ? x : nullptr);
  const std::string* en = c.op == DictOp::TC ? y : st;
  each_pron(w, [&](Phones& p) { triphonise(p, left, right, st, en, bnd); });
}

void remove_stress(DictWord& w, const Phones& a) {
  const std::string mode = a.empty() ? "(null)" : a[0];
  if (mode != "cmu") raise(1450, "RemStress: Unknown stress marking " + mode);
  each_pron(w, [](Phones& p) {
    for (std::string& ph : p)
      if (!ph.empty() && std::isdigit(static_cast<unsigned char>(ph.back()))) ph.pop_back();
  });
}

int apply(DictWord& w, const DictCmd& c, const DictScript& s, const DictEditEnv& env,
          Reporter& rep) {
  const Phones& a = c.args;
  switch (c.op) {
    case DictOp::UW: if (!env.is_input) w.word = to_upper(w.word); break;
    case DictOp::LW: if (!env.is_input) w.word = lower(w.word); break;
    case DictOp::UP: each_pron(w, [](Phones& p) { for (auto& x : p) x = to_upper(x); }); break;
    case DictOp::LP: each_pron(w, [](Phones& p) { for (auto& x : p) x = lower(x); }); break;
    case DictOp::DW: if (in_list(w.word, a)) w.prons.clear(); break;
    case DictOp::DS: return delete_source(w, a, rep);
    case DictOp::DD: delete_def(w, a, rep); break;
    case DictOp::FW: function_word(w, a); break;
    case DictOp::RP:
      each_pron(w, [&](Phones& p) { for (auto& x : p) if (in_list(x, a, 1)) x = a[0]; });
      break;
    case DictOp::RW: replace_word(w, a); break;
    case DictOp::CR: each_pron(w, [&](Phones& p) { context_replace(p, a, s); }); break;
    case DictOp::MP: each_pron(w, [&](Phones& p) { merge_phones(p, a); }); break;
    case DictOp::SP: each_pron(w, [&](Phones& p) { split_phone(p, a); }); break;
    case DictOp::DP:
      each_pron(w, [&](Phones& p) {
        p.erase(std::remove_if(p.begin(), p.end(), [&](const std::string& x) { return in_list(x, a); }),
                p.end());
      });
      break;
    case DictOp::AS: append_silences(w, a, env.boundary); break;
    case DictOp::LC: case DictOp::RC: case DictOp::TC: context_op(w, c, env.boundary); break;
    case DictOp::RS: remove_stress(w, a); break;
    default: break;
  }
  return 0;
}

std::string traced(const DictWord& w, const DictEditEnv& env, int margin) {
  if (w.prons.empty()) return "    ** deleted **\n";
  return env.format ? env.format(w, margin) : "";
}

}  // namespace

int edit_dict_word(DictWord& w, const DictScript& s, const DictEditEnv& env, Reporter& rep) {
  if (s.cmds.empty()) return 0;  // HDMan: no script (or one of DC/IR lines only)
  if (rep.tracing(kDictEdit))
    rep.printf(" editing word %s in dict %s\n", w.word.c_str(), env.dict_name.c_str());
  if (rep.tracing(kDictEditDetail)) rep.print("   before:\n" + traced(w, env, 4));
  int deleted = 0;
  for (const DictCmd& c : s.cmds) {
    if (w.prons.empty()) break;
    deleted += apply(w, c, s, env, rep);
    if (rep.tracing(kDictEditDetail))
      rep.print(std::string("      after ") + dict_op_name(c.op) + ": " +
                (env.format ? env.format(w, 6) : ""));
  }
  if (rep.tracing(kDictEdit)) rep.print("   after:\n" + traced(w, env, 4));
  return deleted;
}

}  // namespace ghtk
