// HHEd's TC and NC: data-driven clustering of states (HTK's Clustering, a
// furthest-neighbour agglomeration) by the divergence of their single
// diagonal Gaussians, each cluster then tied to macro `name`1, `name`2...
// With state occupations loaded (LS/RO), clusters whose occupation is
// below the outlier threshold are merged into their nearest cluster.
#pragma once
#include <string>
#include <unordered_map>

#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/model/itemlist.h"

namespace ghtk {

class Reporter;

struct StateClusterRequest {
  int num_clusters = 1;       // NC: stop at this many clusters
  float threshold = 1.0e15f;  // TC: stop when the closest clusters are this far apart
  std::string macro;
  // LS/RO occupations (nullptr when none are loaded) and RO's threshold.
  const std::unordered_map<const StateInfo*, float>* occupations = nullptr;
  float outlier_threshold = -1.0f;
};

// Returns the number of clusters made. HtkError 2640 for items that are not
// states, 7399 for states that are not single diagonal Gaussians.
int cluster_states(HmmSet& hs, const ItemList& items, const StateClusterRequest& req, Reporter& rep);

}  // namespace ghtk
