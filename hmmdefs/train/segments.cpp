#include "hmmdefs/train/segments.h"

#include <algorithm>

#include "htkio/base/error.h"
#include "htkio/parm/parm.h"
#include "htkio/base/strings.h"

namespace ghtk {

void SegmentStore::add(const float* rows, int frames) {
  data_.insert(data_.end(), rows, rows + size_t(frames) * dim_);
  offset_.push_back(offset_.back() + frames);
}

int SegmentStore::max_length() const {
  int m = 0;
  for (int i = 0; i < count(); ++i) m = std::max(m, length(i));
  return m;
}

int SegmentStore::min_length() const {
  int m = count() ? length(0) : 0;
  for (int i = 1; i < count(); ++i) m = std::min(m, length(i));
  return m;
}

namespace {

// The kind as the data holds it: storage qualifiers are not part of it.
ParmKind data_kind(ParmKind k) { return k & ~ParmKind(HASCOMPX | HASCRCC); }

void check_data(const std::string& fn, const Observations& obs, const DataCheck& c) {
  const ParmKind k = data_kind(obs.kind);
  const bool size_bad = obs.dim() != c.vec_size;
  const bool kind_bad = k != data_kind(c.kind);
  const std::string size_msg =
      strf("CheckData: Vector size in %s[%d] is incompatible with hmm %s[%d]", fn.c_str(),
           obs.dim(), c.model_file.c_str(), c.vec_size);
  if (c.hcompv_style) {
    if (size_bad) raise(c.code, size_msg);
    if (kind_bad)
      raise(c.code, strf("CheckData: Parameterisation in %s is incompatible with hmm %s",
                         fn.c_str(), c.model_file.c_str()));
  } else {
    if (kind_bad)
      raise(c.code, strf("CheckData: Parameterisation in %s[%s] is incompatible with hmm %s[%s]",
                         fn.c_str(), kind_to_string(k).c_str(), c.model_file.c_str(),
                         kind_to_string(data_kind(c.kind)).c_str()));
    if (size_bad) raise(c.code, size_msg);
  }
}

}  // namespace

int visit_segments(const std::string& data_file, const SegmentSource& src,
                   const DataCheck& check, const SegmentFilter& keep,
                   const std::function<void(const float*, int)>& visit) {
  Observations obs;
  try {
    obs = read_observations(data_file, *src.config);
  } catch (HtkError& e) {
    e.wrap(check.code, "LoadFile: Config parameters invalid");
    throw;
  }
  check_data(data_file, obs, check);
  const int n = obs.frames();
  if (src.label.empty()) {
    SegmentSpan all{0, n - 1};
    if (n > 0 && keep(all)) visit(obs.data.data(), n);
    return n;
  }
  const Transcription trans = src.labels->load_for(data_file);
  if (trans.alternatives.empty()) return 0;
  const double period = double(obs.sample_period);
  int visited = 0;
  for (const Label& l : trans.alternatives.front().labels) {
    if (l.name != src.label) continue;
    SegmentSpan sp{int(long(double(l.start) / period)), int(long(double(l.end) / period))};
    if (sp.last >= n) sp.last = n - 1;
    if (sp.first < 0 || sp.first > sp.last || !keep(sp)) continue;
    visit(obs.data.data() + size_t(sp.first) * obs.dim(), sp.length());
    visited += sp.length();
  }
  return visited;
}

}  // namespace ghtk
