#include "tools/hquant.h"

#include "htkio/base/error.h"
#include "htkio/base/show_matrix.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parm.h"
#include "htkio/parm/parm_obs.h"
#include "htkio/parm/waveform_source.h"
#include "htkio/vq/vq_codebook_file.h"

namespace ghtk {
namespace {

constexpr int kTraceTop = 01, kTraceMean = 02, kTraceLoad = 04, kTraceSegs = 010,
              kTraceClusters = 020, kTraceTable = 040;

// A file's table as HParm's buffer holds it, in the configured target kind.
Observations load_table(const std::string& file, const Config& cfg, const char* where) {
  try {
    const ParmSource src = read_parm_source(file, cfg);
    return source_table(src, target_kind(src.file_kind, cfg), cfg);
  } catch (HtkError& e) {
    if (is_buffer_open_failure(e)) add_buffer_frames(e);
    e.wrap(2550, strf("%s: Config parameters invalid", where));
    throw;
  }
}

int vector_size(const Observations& table) {
  return table.dim() - (null_energy_column(table.kind, table.dim()) >= 0 ? 1 : 0);
}

// The training vectors of every stream, kept as HQuant's sequences.
class VectorPool {
 public:
  VectorPool(const HQuantJob& job, Reporter& rep) : job_(job), rep_(rep) {}

  void start(const std::string& first) {
    const Observations t = load_table(first, *job_.config, "Initialise");
    kind_ = t.kind;
    size_ = vector_size(t);
    std::vector<int> w(job_.widths.begin() + 1, job_.widths.end());
    w.resize(job_.num_streams > 0 ? job_.num_streams : 1);
    if (job_.num_streams > 0) check_widths(w);
    layout_ = layout_for(w);
    streams_.resize(layout_.widths.size());
  }

  void load(const std::string& file) {
    int n_obs = 0;
    if (job_.label.empty()) {
      const Observations t = table_of(file);
      for (int i = 0; i < t.frames(); ++i) add(t, i);
      n_obs = t.frames();
    } else {
      n_obs = load_segments(file);
    }
    if (rep_.tracing(kTraceLoad)) {
      std::string line = strf(" %5d obs loaded from %s, streams: ", n_obs, file.c_str());
      for (int w : layout_.widths) line += strf("[%d]", w);
      rep_.print(line + "\n");
      rep_.flush();
    }
  }

  const StreamLayout& layout() const { return layout_; }
  ParmKind kind() const { return kind_; }
  std::vector<const float*> items(int s) const {
    std::vector<const float*> p;
    p.reserve(streams_[s].size() / size_t(layout_.widths[s]));
    for (size_t i = 0; i < streams_[s].size(); i += size_t(layout_.widths[s]))
      p.push_back(streams_[s].data() + i);
    return p;
  }

 private:
  // HQuant's CheckStreamWidths.
  void check_widths(const std::vector<int>& w) {
    int sum = 0;
    for (size_t s = 0; s < w.size(); ++s) {
      if (w[s] > size_)
        raise(2530, strf("CheckStreamWidths: Specified stream %zu width [%d] is wider than data "
                         "[%d]",
                         s + 1, w[s], size_));
      if (job_.widths_set && w[s] == 0)
        raise(2530, strf("CheckStreamWidths: Width for stream %zu must be specified", s + 1));
      sum += w[s];
    }
    if (sum > size_)
      raise(2530, strf("CheckStreamWidths: Specified stream widths are wider than data [%d]",
                       size_));
    for (size_t s = w.size() + 1; s < size_t(kHQuantMaxStreams); ++s)
      if (job_.sizes[s] != kHQuantDefaultSize)
        rep_.warning(-2530,
                     strf("CheckStreamWidths: Codebook size set for non-existent stream %zu", s));
  }

  // HParm's SetStreamWidths: the standard split, or the widths given.
  StreamLayout layout_for(const std::vector<int>& w) const {
    if (w[0] == 0) return stream_widths(kind_, size_, int(w.size()));
    StreamLayout L;
    L.kind = kind_;
    L.widths = w;
    L.energy_separate = energy_stream_separate(kind_, size_, w);
    return L;
  }

  Observations table_of(const std::string& file) const {
    Observations t = load_table(file, *job_.config, "LoadFile");
    if (vector_size(t) != size_)
      raise(2531, strf("CheckData: Wrong vector size in %s [%d], should be [%d]", file.c_str(),
                       vector_size(t), size_));
    if (t.kind != kind_)
      raise(2531, strf("CheckData: Parm kind of %s differs from data already read", file.c_str()));
    return t;
  }

  int load_segments(const std::string& file) {
    const Transcription trans = job_.labels->load_for(file);
    if (trans.alternatives.empty()) return 0;
    std::vector<const Label*> cases;
    for (const Label& l : trans.alternatives.front().labels)
      if (l.name == job_.label) cases.push_back(&l);
    if (cases.empty()) return 0;
    const Observations t = table_of(file);
    const double period = double(t.sample_period);
    int n_obs = 0;
    for (const Label* l : cases) {
      const long st = long(double(l->start) / period);
      long en = long(double(l->end) / period);
      if (rep_.tracing(kTraceSegs))
        rep_.printf(" loading seg %s [%ld->%ld]\n", job_.label.c_str(), st, en);
      if (en >= t.frames()) en = t.frames() - 1;
      for (long j = st; j <= en; ++j, ++n_obs) add(t, int(j));
    }
    return n_obs;
  }

  void add(const Observations& t, int row) {
    extract_observation(t.data.row(row).data(), layout_, v_);
    for (size_t s = 0; s < v_.size(); ++s)
      streams_[s].insert(streams_[s].end(), v_[s].begin(), v_[s].end());
  }

  const HQuantJob& job_;
  Reporter& rep_;
  ParmKind kind_ = 0;
  int size_ = 0;
  StreamLayout layout_;
  std::vector<std::vector<float>> streams_;  // each stream's vectors, end to end
  std::vector<std::vector<float>> v_;
};

// HQuant's -T 2 dump of a stream's global statistics.
std::string show_global(int s, const GlobalStats& g, VqMetric metric) {
  const int w = int(g.mean.size());
  std::string out = strf("Stream %d", s) + show_vector(" global mean:\n", g.mean.data(), w, 20);
  if (metric == VqMetric::InvDiag) out += show_vector("Global variance", g.cov.data(), w, 20);
  if (metric == VqMetric::Full) out += show_trimat("Global covariance", g.cov.data(), w, 20, 20);
  if (metric == VqMetric::Euclid) out += "Using Euclidean distance\n";
  return out;
}

// HTrain's ShowClusterSet (-T 020).
std::string show_clusters(const std::vector<Cluster>& cl, bool tree, VqMetric metric) {
  std::string out = strf("%s Cluster Set: %zu nodes\n", tree ? "Tree" : "Flat", cl.size());
  for (size_t i = 0; i < cl.size(); ++i) {
    const Cluster& c = cl[i];
    const int w = int(c.mean.size());
    out += strf("%zu. size=%d", i + 1, c.size);
    if (!tree) out += strf(" cost=%.3f", double(c.ave_cost));
    out += "\n" + show_vector("  mean", c.mean.data(), w, 20);
    if (metric == VqMetric::InvDiag) out += show_vector("  invdiagC", c.var.data(), w, 20);
    if (metric == VqMetric::Full) out += show_trimat("  fullC", c.inv.data(), w, 20, 20);
  }
  return out;
}

}  // namespace

void run_hquant(const HQuantJob& job, Reporter& rep) {
  VectorPool pool(job, rep);
  pool.start(job.data_files.front());
  for (const std::string& f : job.data_files) pool.load(f);
  VqCodebook cb;
  cb.magic = int(int16_t(pool.kind()));
  cb.tree = job.spec.tree;
  cb.metric = job.spec.metric;
  const StreamLayout& L = pool.layout();
  for (size_t s = 0; s < L.widths.size(); ++s) {
    const int w = L.widths[s];
    if (rep.tracing(kTraceTop))
      rep.printf("%s-clustering data for stream %zu (width %d)\n",
                 job.spec.tree == VqTree::Linear ? "Flat" : "Tree", s + 1, w);
    const std::vector<const float*> items = pool.items(int(s));
    const GlobalStats g = global_stats(items, w, job.spec.metric);
    if (rep.tracing(kTraceMean)) rep.print(show_global(int(s) + 1, g, job.spec.metric));
    const std::vector<Cluster> cl = cluster_stream(items, w, job.sizes[s + 1], job.spec, g);
    if (rep.tracing(kTraceClusters))
      rep.print(show_clusters(cl, job.spec.tree == VqTree::Binary, job.spec.metric));
    cb.streams.push_back(codebook_stream(cl, w, job.spec, g));
  }
  write_vq_codebook(job.vq_file, cb);
  if (rep.tracing(kTraceTop)) {
    std::string line;
    for (const VqStream& s : cb.streams) line += strf("[%zu] ", s.nodes.size());
    rep.print(line + "entries -> " + job.vq_file + "\n");
  }
  if (rep.tracing(kTraceTable)) rep.print(describe_vq_codebook(cb, job.vq_file));
}

}  // namespace ghtk
