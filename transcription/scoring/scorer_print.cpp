// HResults report layout: banners, headers, per-file, per-speaker and
// global lines (HTK and NIST styles), aligned transcriptions and the
// confusion matrix, with HTK's single-precision percentages.
#include <ctime>

#include "htkio/base/strings.h"
#include "transcription/scoring/scorer.h"

namespace ghtk {

namespace {

// HTK computes percentages in two ways: "100.0 * (float)a / (float)b"
// (double arithmetic) and "100.0 * ((float)a / (float)b)" (a float
// quotient), both stored as float. The last printed digit can depend on it.
float pct_double(long a, long b) {
  return static_cast<float>(100.0 * static_cast<double>(static_cast<float>(a)) /
                            static_cast<double>(static_cast<float>(b)));
}
float pct_float(long a, long b) {
  return static_cast<float>(100.0 * static_cast<double>(static_cast<float>(a) /
                                                        static_cast<float>(b)));
}
float complement(float x) { return static_cast<float>(100.0 - x); }

// HTK's PClip: names longer than max keep their last max characters, the
// first of them replaced by '>'.
std::string clip(const std::string& s, size_t max) {
  if (s.size() <= max) return s;
  std::string out = s.substr(s.size() - max);
  out[0] = '>';
  return out;
}

// A NIST box line: left, width times c, right.
std::string nbar(int width, char c, char left, char right) {
  std::string s(1, left);
  if (width > 0) s.append(static_cast<size_t>(width), c);
  return s + right + "\n";
}
const char* kMargin = "    ";

}  // namespace

void ResultsScorer::print_bar(int width, char c, const std::string& title) {
  int tlen = static_cast<int>(title.size());
  if (tlen > 0) tlen += 2;
  int k = (width - tlen) / 2;
  std::string s;
  for (int i = 1; i <= k; ++i) s += c;
  if (tlen > 0) s += " " + title + " ";
  for (int i = k + tlen; i <= width; ++i) s += c;
  out_.print(s + "\n");
}

void ResultsScorer::print_header() {
  if (opt_.date.empty()) {  // HTK dates the report when it prints the header
    std::time_t now = std::time(nullptr);
    opt_.date = std::ctime(&now);
    if (!opt_.date.empty() && opt_.date.back() == '\n') opt_.date.pop_back();
  }
  if (opt_.nist_format) {
    std::string s = kMargin + nbar(61, '-', ',', '.');
    s += std::string(kMargin) + "| HTK Results Analysis at " + opt_.date +
         nbar(35 - static_cast<int>(opt_.date.size()), ' ', ' ', '|');
    std::string r = clip(ref_id_, 54);
    s += std::string(kMargin) + "| Ref: " + r + nbar(54 - static_cast<int>(r.size()), ' ', ' ', '|');
    for (size_t i = 0; i < rec_ids_.size() || i == 0; ++i) {
      std::string c = i < rec_ids_.size() ? clip(rec_ids_[i], 54) : "";
      s += std::string(kMargin) + (i == 0 ? "| Rec: " : "|    : ") + c +
           nbar(54 - static_cast<int>(c.size()), ' ', ' ', '|');
    }
    if (opt_.full) {
      s += kMargin + nbar(61, '-', '|', '|');
      s += std::string(kMargin) + "|      FILE       |  Corr    Sub    Del    Ins    Err         |\n";
    }
    out_.print(s);
  } else {
    print_bar(htk_width_, '=', "HTK Results Analysis");
    std::string s = "  Date: " + opt_.date + "\n";
    s += "  Ref : " + clip(ref_id_, 70) + "\n";
    for (size_t i = 0; i < rec_ids_.size() || i == 0; ++i)
      s += (i == 0 ? "  Rec : " : "      : ") +
           (i < rec_ids_.size() ? clip(rec_ids_[i], 70) : std::string()) + "\n";
    out_.print(s);
  }
  header_printed_ = true;
}

void ResultsScorer::print_file(const std::string& name, const AlignCounts& c) {
  if (!header_printed_) {
    print_header();
    if (!opt_.nist_format) print_bar(htk_width_, '-', "File Results");
  }
  int nc = c.hit + c.del + c.sub;
  float accuracy = pct_float(c.hit - c.ins, nc);
  float correct = pct_float(c.hit, nc);
  if (opt_.nist_format) {
    out_.print(kMargin + nbar(61, '-', '|', '|'));
    out_.printf("%s| %15s |%7.2f%7.2f%7.2f%7.2f%7.2f        |\n", kMargin, clip(name, 15).c_str(),
                correct, pct_double(c.sub, nc), pct_double(c.del, nc), pct_double(c.ins, nc),
                complement(accuracy));
  } else {
    out_.printf("%s:  %6.2f(%6.2f)  [H=%4d, D=%3d, S=%3d, I=%3d, N=%3d]\n", name.c_str(), correct,
                accuracy, c.hit, c.del, c.sub, c.ins, nc);
  }
}

void ResultsScorer::print_aligned(const std::string& lab_name, const std::string& rec_name,
                                  const Alignment& a, const std::vector<int>& ref,
                                  const std::vector<int>& test) {
  std::string lab = " LAB: ", rec = " REC: ";
  for (const AlignStep& s : a.path()) {
    int r = s.ref_index >= 0 ? ref[s.ref_index] : -1;
    int t = s.test_index >= 0 ? test[s.test_index] : -1;
    if (r == null_id_ || t == null_id_) continue;
    const std::string& rl = r >= 0 ? name_of(r) : std::string();
    const std::string& tl = t >= 0 ? name_of(t) : std::string();
    size_t width = std::max(rl.size(), tl.size()) + 1;
    lab += rl + std::string(width - rl.size(), ' ');
    rec += tl + std::string(width - tl.size(), ' ');
  }
  out_.print("Aligned transcription: " + lab_name + " vs " + rec_name + "\n" + lab + "\n" + rec +
             "\n");
}

void ResultsScorer::print_speakers() {
  if (!header_printed_) print_header();
  if (opt_.nist_format) {
    out_.print(kMargin + nbar(61, '-', '|', '|'));
    out_.print(std::string(kMargin) +
               "|    SPKR | # Snt |  Corr    Sub    Del    Ins    Err  S. Err |\n");
  } else {
    print_bar(htk_width_, '-', "Speaker Results");
    out_.print("spkr: %Corr( %Acc )  [ Hits, Dels, Subs, Ins, #Words] %S.Corr [ #Sent ]\n");
    print_bar(htk_width_, '-', "");
  }
  for (const auto& [name, s] : speakers_) {
    int nc = s.hit + s.del + s.sub;
    float accuracy = pct_double(s.hit - s.ins, s.nsyms);
    float correct = pct_double(s.hit, s.nsyms);
    float phrcorrect = pct_float(s.phrcor, s.nphr);
    if (opt_.nist_format) {
      out_.print(kMargin + nbar(61, '-', '|', '|'));
      out_.printf("%s| %7s |%5d  |%7.2f%7.2f%7.2f%7.2f%7.2f%7.2f |\n", kMargin,
                  clip(name, 7).c_str(), s.nphr, correct, pct_double(s.sub, nc),
                  pct_double(s.del, nc), pct_double(s.ins, nc), complement(accuracy),
                  100.0 - phrcorrect);
    } else {
      out_.printf("%s: %6.2f(%6.2f)  [H=%4d, D=%3d, S=%3d, I=%3d, N=%4d] %6.2f [N=%3d]\n",
                  clip(name, 8).c_str(), correct, accuracy, s.hit, s.del, s.sub, s.ins, nc,
                  phrcorrect, s.nphr);
    }
  }
}

void ResultsScorer::print_global() {
  if (!header_printed_) print_header();
  float accuracy = pct_double(hits_ - ins_, nsyms_);
  float correct = pct_double(hits_, nsyms_);
  float phrcorrect = pct_float(phrcor_, nphr_);
  if (opt_.nist_format) {
    if (!opt_.speaker_mask) {
      out_.print(kMargin + nbar(61, '=', '|', '|'));
      out_.print(std::string(kMargin) +
                 "|           # Snt |  Corr    Sub    Del    Ins    Err  S. Err |\n");
      out_.print(kMargin + nbar(61, '-', '|', '|'));
    } else {
      print_speakers();
      out_.print(kMargin + nbar(61, '=', '|', '|'));
    }
    out_.printf("%s| Sum/Avg |%5ld  |%7.2f%7.2f%7.2f%7.2f%7.2f%7.2f |\n", kMargin, nphr_, correct,
                pct_double(sub_, nsyms_), pct_double(del_, nsyms_), pct_double(ins_, nsyms_),
                complement(accuracy), 100.0 - phrcorrect);
    out_.print(kMargin + nbar(61, '-', '`', '\''));
    if (opt_.phone_stats) print_confusion();
  } else {
    if (opt_.speaker_mask) print_speakers();
    print_bar(htk_width_, '-', "Overall Results");
    out_.printf("%s: %%Correct=%.2f [H=%ld, S=%ld, N=%ld]\n", opt_.phrase_label.c_str(),
                phrcorrect, phrcor_, nphr_ - phrcor_, nphr_);
    out_.printf("%s: %%Corr=%.2f, Acc=%.2f [H=%ld, D=%ld, S=%ld, I=%ld, N=%ld]\n",
                opt_.unit_label.c_str(), correct, accuracy, hits_, del_, sub_, ins_, nsyms_);
    if (opt_.phone_stats) print_confusion();
    print_bar(htk_width_, '=', "");
  }
  if (speaker_fails_ > 0)
    out_.printf("\n** Speaker Pattern '%s' Failed %d Times **\n\n", opt_.speaker_mask->c_str(),
                speaker_fails_);
}

void ResultsScorer::print_confusion() {
  size_t n = list_ids_.size();
  size_t maxlen = 0;
  for (int id : list_ids_) maxlen = std::max(maxlen, name_of(id).size());
  maxlen = std::min(maxlen, static_cast<size_t>(std::max(opt_.max_word_len, 0)));
  print_bar(htk_width_, '-', "Confusion Matrix");
  std::vector<bool> seen(n);
  for (size_t j = 0; j < n; ++j) {
    int k = con_ins_[j];
    for (size_t i = 0; i < n; ++i) k += con_[i][j];
    seen[j] = k != 0;
  }
  std::string s;
  for (size_t row = 0; row < maxlen; ++row) {
    s += "     ";
    for (size_t i = 0; i < n; ++i) {
      if (!seen[i]) continue;
      const std::string& name = name_of(list_ids_[i]);
      s += "  ";
      s += row < name.size() ? name[row] : ' ';
      s += ' ';
    }
    if (row + 1 == maxlen) s += " Del [ %c / %e]";
    s += "\n";
  }
  for (size_t i = 0; i < n; ++i) {
    int k = con_del_[i];
    for (size_t j = 0; j < n; ++j) k += con_[i][j];
    if (k == 0) continue;
    s += strf("%4s ", name_of(list_ids_[i]).substr(0, 4).c_str());
    int rowerr = 0;
    for (size_t j = 0; j < n; ++j) {
      if (!seen[j]) continue;
      int err = con_[i][j];
      if (i != j) rowerr += err;
      s += err < 100 ? strf(" %2d ", err) : strf("%4d", err);
    }
    s += strf("%4d", con_del_[i]);
    if (rowerr > 0)
      s += strf(" [%4.1f/%3.1f]\n", pct_double(con_[i][i], con_[i][i] + rowerr),
                pct_double(rowerr, nsyms_));
    else
      s += "\n";
  }
  s += "Ins ";
  for (size_t j = 0; j < n; ++j)
    if (seen[j]) s += strf("%4d", con_ins_[j]);
  out_.print(s + "\n");
}

}  // namespace ghtk
