#include "tools/hlist.h"

#include <optional>
#include <vector>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/parm/extname.h"
#include "htkio/parm/parm.h"
#include "htkio/parm/parm_obs.h"
#include "htkio/parm/waveform_source.h"
#include "tools/tool_hmm_set.h"

namespace ghtk {
namespace {

struct Heading {
  std::string title;  // "Source: name" or "Target"
  std::string format = "HTK";
  ParmKind kind = 0;
  double period = 0;  // 100 ns
  int samp_size = 0;
  int comps = 0;
  long samples = 0;
};

class Lister {
 public:
  Lister(const ListOptions& o, Reporter& r) : opt_(o), out_(r) {}

  void bar(const std::string& title) {
    if (opt_.raw) return;
    const int len = static_cast<int>(title.size());
    int n = (width_ - len) / 2;
    std::string s;
    for (int i = 1; i < n; ++i) s += '-';
    s += " " + title + " ";
    n = width_ - n - len;
    for (int i = 1; i < n; ++i) s += '-';
    out_.print(s + "\n");
  }

  void heading(const Heading& h) {
    bar(h.title);
    const char* nl = width_ < 60 ? "\n" : "";
    out_.print(strf("  Sample Bytes:  %-7d%s", h.samp_size, nl));
    out_.print("  Sample Kind:   " + kind_to_string(h.kind) + "\n");
    out_.print(strf("  Num Comps:     %-7d%s", h.comps, nl));
    out_.print(strf("  Sample Period: %.1f us\n", h.period / 10.0));
    out_.print(strf("  Num Samples:   %-7ld%s", h.samples, nl));
    out_.print("  File Format:   " + h.format + "\n");
  }

  void data_bar(long st, long en) { bar(strf("Samples: %ld->%ld", st < 0 ? 0 : st, en)); }

  void set_width(int item_width) { width_ = item_width * (opt_.items + 1); }

  // The source as stored: a waveform's samples, or a parameter file's frames.
  void source_heading(const ParmSource& src) {
    Heading h;
    h.title = "Source: " + src.name;
    h.format = src.format;
    h.kind = src.file_kind;
    h.comps = src.dim;
    const ParmKind b = base_kind(src.file_kind);
    h.samp_size = src.dim * 4;
    if (has(src.file_kind, HASCOMPX) || b == IREFC || b == DISCRETE) h.samp_size /= 2;
    if (b == WAVEFORM) h.samp_size = 2;
    h.samples = src.obs.frames();
    h.period = b == WAVEFORM ? src.wave_period : double(src.header.sample_period);
    heading(h);
  }

  void wave(const ParmSource& src) {
    set_width(7);
    const long n_samples = src.obs.frames();
    if (opt_.source_header) source_heading(src);
    if (!(opt_.print_data || opt_.start > -1 || opt_.end > -1)) return;
    // HTK's arithmetic, including its count when only -e is given.
    long ns = n_samples, idx = 0;
    if (opt_.start > -1) {
      idx = opt_.start;
      ns -= opt_.start;
    }
    if (opt_.end > -1 && ns > opt_.end - opt_.start + 1) ns = opt_.end - opt_.start + 1;
    data_bar(idx, idx + ns - 1);
    const float* d = src.obs.data.data();
    while (ns > 0) {
      long np = ns > opt_.items ? opt_.items : ns;
      std::string line = opt_.raw ? std::string() : strf("%5ld: ", idx);
      for (long i = 0; i < np; ++i)
        line += strf("%7d", idx + i < n_samples ? int(d[idx + i]) : 0);
      out_.print(line + "\n");
      idx += np;
      ns -= np;
    }
  }

  void parms(const ParmSource& src, const Config& cfg) {
    const ParmKind tgt = target_kind(src.file_kind, cfg);
    const std::optional<FeatureXForm> xf = observation_xform(cfg);  // MATTRANFN
    const Observations table = source_table(src, tgt, cfg, &out_, xform_ptr(xf));
    set_width(8);
    const long n = table.frames();
    const int vec_size = table.dim() - (null_energy_column(tgt, table.dim()) >= 0 ? 1 : 0);
    if (opt_.source_header) source_heading(src);
    if (opt_.target_header) {
      Heading h;
      h.title = "Target";
      h.kind = tgt;
      h.comps = vec_size;
      h.samp_size = vec_size * 4 / (base_kind(tgt) == DISCRETE ? 2 : 1);
      h.samples = n;
      h.period = double(table.sample_period);
      heading(h);
    }
    const StreamLayout layout = stream_widths(tgt, vec_size, opt_.streams);
    if (opt_.force_discrete && base_kind(tgt) != DISCRETE && !has(tgt, HASVQ))
      raise(6373, "MakeObservation: No way to force discrete observation");
    // -d shows a _V observation as its symbols only.
    StreamLayout shown = layout;
    if (opt_.force_discrete) shown.discrete = true;
    if (opt_.structure) {
      bar("Observation Structure");
      out_.print(explain_observation(shown, opt_.items));
    }
    if (!(opt_.print_data || opt_.start > -1 || opt_.end > -1)) return;
    data_bar(opt_.start, opt_.end);
    std::vector<std::vector<float>> v;
    std::vector<int> vq;
    const bool quantise = has(tgt, HASVQ) && base_kind(tgt) != DISCRETE;
    const long first = opt_.start < 0 ? 0 : opt_.start;
    const long last = opt_.end < 0 ? n - 1 : std::min(opt_.end, n - 1);
    for (long i = first; i <= last; ++i) {
      extract_observation(table.data.row(i).data(), layout, v);
      if (quantise) {
        vq.resize(v.size());
        for (size_t s = 0; s < v.size(); ++s)
          vq[s] = vq_index(*opt_.codebook, int(s), v[s].data(), int(v[s].size()));
      }
      if (opt_.raw) {
        std::string line;
        for (float x : v[0]) line += strf("%e ", x);
        out_.print(line + "\n");
      } else {
        out_.print(print_observation(i, shown, v, opt_.items, vq));
      }
    }
  }

 private:
  const ListOptions& opt_;
  Reporter& out_;
  int width_ = 0;
};

}  // namespace

void list_file(const std::string& file, const ListOptions& opt, const Config& cfg, Reporter& out) {
  Config c = cfg;
  if (!opt.format.empty()) c.set("HPARM", "SOURCEFORMAT", opt.format);
  Lister lister(opt, out);
  // HList lists a waveform when the target is WAVEFORM, or unset and the
  // file holds one; it looks at the header first in the second case.
  ParmKind tgt = ANON;
  if (auto s = c.get_string("HLIST", "TARGETKIND")) tgt = kind_from_string(*s);
  if (tgt == ANON && opt.format.empty()) check_parm_header(file, c, 1110, 1113);
  ParmSource src;
  try {
    src = read_parm_source(file, c);
  } catch (HtkError& e) {
    if (!is_buffer_open_failure(e)) throw;
    if (tgt == WAVEFORM || tgt == ANON) throw e.wrap(1113, "ListWavefromFile: OpenWaveInput failed");
    throw add_buffer_frames(e).wrap(1150, "ListParms: Config parameters invalid");
  }
  const bool file_wave = base_kind(src.file_kind) == WAVEFORM;
  if (tgt == WAVEFORM && !file_wave)
    raise(6251, "ListWavefromFile: sample kind of " + src.name + " is not WAVEFORM");
  if (tgt == WAVEFORM || (tgt == ANON && file_wave))
    lister.wave(src);
  else
    lister.parms(src, c);
  lister.bar("END");
}

}  // namespace ghtk
