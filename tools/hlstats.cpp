#include "tools/hlstats.h"

#include <algorithm>
#include <set>

#include "hmmdefs/mmf/hmmlist.h"
#include "hmmdefs/model/hmmset.h"
#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

constexpr int kTraceBasic = 1, kTraceFiles = 8;

// The label list as HTK's MakeHMMSet builds it (the start and end labels
// added as models of their own when missing), physical models in
// macro-table order: by hash bucket, the newest first in a bucket.
LabelInventory load_inventory(const HLStatsJob& job) {
  std::vector<HmmListEntry> list;
  try {
    if (!file_exists(job.label_list))
      throw HtkError(5010, "InitSource: Cannot open source file " + job.label_list)
          .wrap(7010, "InitHMMSet: Can't open list file " + job.label_list);
    list = read_hmm_list(job.label_list);
    std::set<std::string> seen;
    for (const auto& e : list)
      if (!seen.insert(e.logical).second)
        throw HtkError(7036, "CreateHMM: multiple use of logical HMM name " + e.logical)
            .wrap(7060, "InitHMMSet: Error in CreateHMM");
  } catch (HtkError& e) {
    throw e.wrap(1328, "Initstats: MakeHMMSet failed");
  }
  for (const std::string& s : {job.stats.enter, job.stats.exit})
    if (std::none_of(list.begin(), list.end(), [&](const HmmListEntry& e) { return e.logical == s; }))
      list.push_back({s, s});
  LabelInventory inv;
  std::vector<std::string> phys;  // in creation order
  for (const auto& e : list)
    if (std::find(phys.begin(), phys.end(), e.physical) == phys.end()) phys.push_back(e.physical);
  std::vector<size_t> order(phys.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const uint32_t ha = macro_hash(phys[a]), hb = macro_hash(phys[b]);
    return ha != hb ? ha < hb : a > b;
  });
  for (size_t i : order) inv.physical.push_back(phys[i]);
  for (const auto& e : list) {
    inv.logical.push_back(e.logical);
    inv.physical_of.push_back(static_cast<int>(
        std::find(inv.physical.begin(), inv.physical.end(), e.physical) - inv.physical.begin()));
  }
  return inv;
}

void print_settings(const HLStatsJob& job, Reporter& rep) {
  if (job.logical_limit >= 0 || job.physical_limit >= 0) {
    rep.print("Computing Label Occurrence Statistics\n");
    if (job.physical_limit >= 0) rep.printf("  upto %d physical\n", job.physical_limit);
    if (job.logical_limit >= 0) rep.printf("  upto %d logical\n", job.logical_limit);
  }
  if (!job.bigram_file.empty()) {
    rep.print("Computing Bigram Statistics\n");
    if (job.backoff) {
      rep.printf("  unifloor = %f\n", job.bigram.uni_floor);
      rep.printf("  bgthresh = %d\n", job.bigram.threshold);
      rep.printf("  discount = %f\n", job.bigram.discount);
    } else {
      rep.printf("  bigfloor = %f\n", job.bigram.floor);
    }
  }
  if (job.durations) rep.print("Computing Label Duration Statistics\n");
}

void gather(const LabelStore& store, const std::string& name, LabelStats& st, Reporter& rep) {
  if (rep.tracing(kTraceFiles)) rep.printf("  Processing file %s\n", name.c_str());
  Transcription t = store.load(name);
  if (t.alternatives.empty()) rep.warning(1330, "HLStats: Empty file " + name);
  else st.add(t.alternatives[0]);
}

}  // namespace

void run_hlstats(const HLStatsJob& job, Reporter& rep) {
  LabelStore store;
  for (const std::string& m : job.mlfs) store.add_mlf(m);
  store.set_options(job.labels);
  LabelStats st(load_inventory(job), job.stats);
  if (rep.tracing(kTraceBasic)) {
    print_settings(job, rep);
    rep.printf("\n\nRead Label list - %d/%d labels\n", st.size(), st.num_physical());
  }
  for (const std::string& f : job.label_files) {
    if (!is_mlf_file(f)) {
      gather(store, f, st, rep);
      continue;
    }
    const size_t idx = store.num_mlfs();
    store.add_mlf(f);
    for (const std::string& p : store.entry_patterns(idx)) gather(store, p, st, rep);
  }
  if (job.durations) rep.print(st.durations());
  if (!job.bigram_file.empty()) {
    std::string text = job.backoff ? backoff_bigram_text(st, job.bigram, rep)
                                   : matrix_bigram_text(st, job.bigram, rep);
    write_file_atomic(job.bigram_file, text, 8110);
  }
  if (!job.list_file.empty()) write_file_atomic(job.list_file, st.covering_list(), 1311);
  if (job.logical_limit >= 0) rep.print(st.logical_counts(job.logical_limit));
  if (job.physical_limit >= 0) rep.print(st.physical_counts(job.physical_limit));
  if (job.logical_limit >= 0 || job.physical_limit >= 0) rep.print("\n");
}

}  // namespace ghtk
