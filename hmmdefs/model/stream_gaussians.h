// The Gaussians of a model set grouped by data stream, evaluated as HTK
// 3.4.1 evaluates them (HModel's MOutP): diagonal ones as IDOutP in
// GaussBlocks (single precision, many per vector instruction), full
// covariance ones as FOutP. Each stream's Gaussians see their own part
// of the frame (the frame is in stream order). One frame's values are
// cached per user in a Cache, so that shared Gaussians are computed once.
#pragma once
#include <utility>
#include <vector>

#include "hmmdefs/model/gauss_blocks.h"
#include "hmmdefs/model/hmmset.h"

namespace ghtk {

class StreamGaussians {
 public:
  struct Cache {
    std::vector<float> value;       // diagonal: by block lane; then one per full Gaussian
    std::vector<long> block_stamp;  // frame of each group's values
    std::vector<long> full_stamp;
  };

  StreamGaussians() = default;
  // gaussians[g] = (stream, pdf), 0-based streams of widths swidth; the
  // pdfs must be DIAGC or FULLC (HtkError 7399 otherwise) and outlive this
  // object. blocks_per_group as GaussBlocks.
  StreamGaussians(const std::vector<int>& swidth,
                  const std::vector<std::pair<int, const MixPdf*>>& gaussians, int blocks_per_group);

  int size() const { return static_cast<int>(where_.size()); }
  Cache make_cache() const;
  // log N(x_s; g) of Gaussian g, x the whole frame (in stream order), for
  // frame number stamp (values of the same stamp are reused).
  float log_prob(int g, const float* frame, long stamp, Cache& c) const {
    const Where& w = where_[g];
    if (w.full) return full_log_prob(w, frame, stamp, c);
    const int b = w.group;
    if (c.block_stamp[b] != stamp) {
      c.block_stamp[b] = stamp;
      const Group& gr = groups_[b];
      blocks_[gr.stream].eval(gr.local, frame + offset_[gr.stream],
                              &c.value[static_cast<size_t>(b) * group_size_]);
    }
    return c.value[static_cast<size_t>(b) * group_size_ + w.lane];
  }

 private:
  struct Where {
    bool full = false;
    int stream = 0;
    int group = 0, lane = 0;  // diagonal: global group, lane in it; full: slot
  };
  struct Group {
    int stream = 0, local = 0;  // the stream's GaussBlocks group
  };
  float full_log_prob(const Where& w, const float* frame, long stamp, Cache& c) const;

  int group_size_ = GaussBlocks::kLanes;
  std::vector<int> offset_;             // per stream: first component in the frame
  std::vector<GaussBlocks> blocks_;     // per stream
  std::vector<Group> groups_;           // all streams' groups, stream by stream
  std::vector<Where> where_;            // per Gaussian
  std::vector<const MixPdf*> full_;     // full covariance Gaussians, by slot
};

}  // namespace ghtk
