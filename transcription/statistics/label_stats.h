// HLStats' statistics over transcriptions: label counts (logical and
// physical), durations, the labels seen, and the bigram counts, as HTK
// 3.4.1's HLStats gathers them. Labels are looked up in a label list (an
// HMM list: logical names, each with its physical model); labels not in it
// count as "!NULL". The start and end labels (-s) frame every sentence.
#pragma once
#include <string>
#include <unordered_map>
#include <vector>

#include "htkio/labels/label.h"
#include "transcription/statistics/bigram_counts.h"

namespace ghtk {

// The label list as HTK holds it: each logical name with the index of its
// physical model; the physical models in HTK's macro-table order (which
// breaks ties of physical counts). The start and end labels must be in
// it (HLStats adds them when the list lacks them).
struct LabelInventory {
  std::vector<std::string> logical;
  std::vector<int> physical_of;
  std::vector<std::string> physical;
};

struct LabelStatsOptions {
  std::string enter = "!ENTER", exit = "!EXIT";  // -s
  bool bigram = false;                           // -b: count bigrams
  int hash_size = 0;                             // -h: 0 small, 1 medium, 2 large
};

class LabelStats {
 public:
  LabelStats(const LabelInventory& inv, const LabelStatsOptions& opt);
  // Adds one transcription's first label list.
  void add(const LabelList& ll);

  // HLStats' printouts (-d, -c N, -p N) and the -l list.
  std::string durations() const;
  std::string logical_counts(int limit) const;
  std::string physical_counts(int limit) const;
  std::string covering_list() const;

  // Labels 1..size() in HLStats' order (start label first, end label
  // last, the others in strcmp order); 0 is "!NULL".
  int size() const { return static_cast<int>(lab_.size()) - 1; }
  const std::string& name(int i) const { return lab_[i].name; }
  int count(int i) const { return lab_[i].count; }
  int num_physical() const { return static_cast<int>(phys_.size()) - 1; }
  int enter() const { return enter_; }
  int exit() const { return exit_; }
  const BigramCounts& bigrams() const { return bigrams_; }

 private:
  struct Logical {
    std::string name;
    int count = 0;
    int physical = 0;  // index in phys_
    float min_dur = 1e30f, max_dur = 0.0f, sum_dur = 0.0f;
  };
  struct Physical {
    std::string name;
    int count = 0;
  };
  int index_of(const std::string& name) const;
  // The entries after "!NULL" in HTK's order of its count printouts.
  template <class Entry>
  std::vector<const Entry*> by_count(const std::vector<Entry>& table) const;

  LabelStatsOptions opt_;
  std::vector<Logical> lab_;
  std::vector<Physical> phys_;
  std::unordered_map<std::string, int> index_;  // HTK's LabId aux
  int enter_ = 0, exit_ = 0;
  BigramCounts bigrams_;
};

}  // namespace ghtk
