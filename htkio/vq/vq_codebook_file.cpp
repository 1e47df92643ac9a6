#include "htkio/vq/vq_codebook_file.h"

#include <cstdint>
#include <cstdlib>
#include <map>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/show_matrix.h"
#include "htkio/base/strings.h"
#include "htkio/base/text_source.h"

namespace ghtk {
namespace {

constexpr int kMaxNodes = 5000;  // HVQ's MAXVQNODES
constexpr int kMaxStreams = 4;   // HTK's SMAX - 1

// Numbers read as HTK reads them with fscanf("%d") / ("%e"), positions
// reported as its SrcPosition does.
class NumberReader {
 public:
  NumberReader(const std::string& text, const std::string& origin)
      : text_(text), src_(text, origin) {}

  bool read_int(int& x) {
    const char* start = skip_space();
    char* end = nullptr;
    const long v = std::strtol(start, &end, 10);
    if (end == start) return false;
    advance(end - start);
    x = int(v);
    return true;
  }

  // Appends up to n numbers to x; false at the first that cannot be read
  // (x grows only with what the text holds).
  bool read_floats(std::vector<float>& x, size_t n) {
    for (size_t i = 0; i < n; ++i) {
      const char* start = skip_space();
      char* end = nullptr;
      const float v = std::strtof(start, &end);
      if (end == start) return false;
      advance(end - start);
      x.push_back(v);
    }
    return true;
  }

  std::string position() const { return src_.position(); }

 private:
  // fscanf leaves the character that ends a number (or fails one) unread.
  const char* skip_space() {
    while (pos_ < text_.size() && TextSource::space(static_cast<unsigned char>(text_[pos_]))) {
      src_.get();
      ++pos_;
    }
    return text_.c_str() + pos_;
  }
  void advance(long n) {
    for (long i = 0; i < n; ++i) src_.get();
    pos_ += size_t(n);
  }

  const std::string& text_;
  TextSource src_;
  size_t pos_ = 0;
};

// HVQ's GetVal: a short, range checked unless lo == hi == 0.
int get_val(NumberReader& in, int lo, int hi, const char* item) {
  int x = 0;
  if (!in.read_int(x)) raise(6150, strf("GetVal: cant read %s at %s", item, in.position().c_str()));
  const int v = int16_t(x);
  if ((lo != 0 || hi != 0) && (v < lo || v > hi))
    raise(6151, strf("GetVal: %s out of range at %s", item, in.position().c_str()));
  return v;
}

struct RawNode {
  int stream = 0, nid = 0, lid = 0, rid = 0;
  VqNode node;
};

RawNode read_node(NumberReader& in, const VqCodebook& cb) {
  RawNode r;
  r.stream = get_val(in, 1, int(cb.streams.size()), "stream index");
  VqNode& n = r.node;
  n.vqidx = get_val(in, 0, 0, "VQ Index");
  r.nid = get_val(in, 0, 0, "Node Id");
  r.lid = get_val(in, 0, 0, "Left Id");
  r.rid = get_val(in, 0, 0, "Right Id");
  const int w = cb.streams[r.stream - 1].width;
  if (!in.read_floats(n.mean, w))
    raise(6150, "GetNode: cannot read mean vector at " + in.position());
  if (cb.metric == VqMetric::InvDiag && !in.read_floats(n.cov, w))
    raise(6150, "GetNode: cannot read variance vector at " + in.position());
  if (cb.metric == VqMetric::Full) {
    // Stored column by column of the lower triangle; held packed by rows.
    std::vector<float> cols;
    if (!in.read_floats(cols, size_t(w) * (w + 1) / 2))
      raise(6150, "GetNode: cannot read covariance matrix at " + in.position());
    n.cov.resize(cols.size());
    size_t k = 0;
    for (int j = 0; j < w; ++j)
      for (int i = j; i < w; ++i) n.cov[size_t(i) * (i + 1) / 2 + j] = cols[k++];
  }
  n.gconst = vq_gconst(n, cb.metric);
  return r;
}

// HVQ's SortEntries: the tree below id, each id taken once (the last read
// of a repeated id first, as HTK's list holds them newest first).
class TreeBuilder {
 public:
  explicit TreeBuilder(std::vector<RawNode>& raw) : raw_(raw) {
    for (size_t i = 0; i < raw.size(); ++i) by_id_.emplace(raw[i].nid, i);
  }
  int build(int id, std::vector<VqNode>& out) {
    auto it = by_id_.upper_bound(id);
    if (it == by_id_.begin() || (--it)->first != id)
      raise(6173, strf("SortEntries: cannot find node %d", id));
    RawNode& r = raw_[it->second];
    by_id_.erase(it);
    const int me = int(out.size());
    out.push_back(r.node);
    if (r.lid != 0) {
      const int l = build(r.lid, out);
      out[me].left = l;
    }
    if (r.rid != 0) {
      const int rt = build(r.rid, out);
      out[me].right = rt;
    }
    return me;
  }

 private:
  std::vector<RawNode>& raw_;
  std::multimap<int, size_t> by_id_;
};

void write_floats(std::string& out, const float* v, int n) {
  for (int i = 0; i < n; ++i) out += strf(" %e", double(v[i]));
}

// The nodes depth first (StoreVQTab's order) and the ids MarkTree gives
// them in that order (1, 2, ...; 0 for no node).
struct Numbering {
  std::vector<int> order, id;
  int of(int node) const { return node >= 0 ? id[node] : 0; }
};

Numbering number_nodes(const std::vector<VqNode>& nodes) {
  Numbering n;
  n.id.assign(nodes.size(), 0);
  std::vector<int> todo{0};
  while (!todo.empty()) {
    const int i = todo.back();
    todo.pop_back();
    n.order.push_back(i);
    n.id[i] = int(n.order.size());
    if (nodes[i].right >= 0) todo.push_back(nodes[i].right);
    if (nodes[i].left >= 0) todo.push_back(nodes[i].left);
  }
  return n;
}

void write_cov(std::string& out, const VqNode& n, VqMetric metric) {
  const int w = int(n.mean.size());
  if (metric == VqMetric::InvDiag) {
    write_floats(out, n.cov.data(), w);
    out += '\n';
  } else if (metric == VqMetric::Full) {
    for (int j = 0; j < w; ++j) {
      for (int r = j; r < w; ++r) write_floats(out, &n.cov[size_t(r) * (r + 1) / 2 + j], 1);
      out += '\n';
    }
  }
}

void write_stream(std::string& out, const VqCodebook& cb, int s) {
  const std::vector<VqNode>& nodes = cb.streams[s].nodes;
  if (nodes.empty()) return;
  const Numbering num = number_nodes(nodes);
  for (int i : num.order) {
    const VqNode& n = nodes[i];
    out += strf("%d %d %d %d %d\n", s + 1, n.vqidx, num.of(i), num.of(n.left), num.of(n.right));
    write_floats(out, n.mean.data(), int(n.mean.size()));
    out += '\n';
    write_cov(out, n, cb.metric);
    out += '\n';
  }
}

}  // namespace

VqCodebook parse_vq_codebook(const std::string& text, const std::string& origin, int magic) {
  NumberReader in(text, origin);
  VqCodebook cb;
  cb.magic = get_val(in, 0, 0, "magic number");
  if (magic != 0 && magic != cb.magic)
    raise(6170, strf("LoadVQTab: %s has magic=%d but reqd magic=%d", origin.c_str(), cb.magic,
                     magic));
  cb.tree = VqTree(get_val(in, 0, 1, "tree type"));
  const int ck = get_val(in, 0, 5, "cov kind");
  if (ck != 1 && ck != 2 && ck != 5) raise(6172, strf("CKCheck: bad covkind %d", ck));
  cb.metric = VqMetric(ck);
  const int num_nodes = get_val(in, 1, kMaxNodes, "number of nodes");
  cb.streams.resize(get_val(in, 1, kMaxStreams, "number of streams"));
  for (VqStream& s : cb.streams) s.width = get_val(in, 1, 10000, "stream width");
  std::vector<std::vector<RawNode>> raw(cb.streams.size());
  for (int i = 0; i < num_nodes; ++i) {
    RawNode r = read_node(in, cb);
    raw[r.stream - 1].push_back(std::move(r));
  }
  for (size_t s = 0; s < cb.streams.size(); ++s) TreeBuilder(raw[s]).build(1, cb.streams[s].nodes);
  return cb;
}

VqCodebook read_vq_codebook(const std::string& path, int magic) {
  return parse_vq_codebook(read_source_file(path, 6110, "LoadVQTab: Can't open file"), path,
                           magic);
}

std::string format_vq_codebook(const VqCodebook& cb) {
  std::string out = strf("%d %d %d %d %d ", cb.magic, int(cb.tree), int(cb.metric),
                         cb.num_nodes(), int(cb.streams.size()));
  for (const VqStream& s : cb.streams) out += strf("%d ", s.width);
  out += '\n';
  for (size_t s = 0; s < cb.streams.size(); ++s) write_stream(out, cb, int(s));
  return out;
}

std::string describe_vq_codebook(const VqCodebook& cb, const std::string& name) {
  static const char* metric[] = {"", "Inv Diag ", "Inv Full ", "", "", "Euclidean "};
  std::string out = "VQTable " + name + ": " +
                    (cb.tree == VqTree::Linear ? "LinTree " : "BinTree ") + metric[int(cb.metric)];
  out += strf(" magic=%d nodes=%d\n", cb.magic, cb.num_nodes());
  for (size_t s = 0; s < cb.streams.size(); ++s) {
    out += strf("Stream %zu\n", s + 1);
    const std::vector<VqNode>& nodes = cb.streams[s].nodes;
    if (nodes.empty()) continue;
    const Numbering num = number_nodes(nodes);
    for (int i : num.order) {
      const VqNode& n = nodes[i];
      const int w = int(n.mean.size());
      out += strf("vqidx=%d ids=[%d %d %d]\n", n.vqidx, num.of(i), num.of(n.left),
                  num.of(n.right));
      out += show_vector("Mean", n.mean.data(), w, 10);
      if (cb.metric == VqMetric::InvDiag) out += show_vector("IVar", n.cov.data(), w, 10);
      if (cb.metric == VqMetric::Full) out += show_trimat("ICov", n.cov.data(), w, 10, 10);
      out += "\n";
    }
  }
  return out;
}

void write_vq_codebook(const std::string& path, const VqCodebook& cb) {
  write_file_atomic(path, format_vq_codebook(cb), 6111, "StoreVQTab: cannot create file");
}

}  // namespace ghtk
