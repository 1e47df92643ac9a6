// VQ codebook files as HVQ reads and writes them (LoadVQTab, StoreVQTab):
// text, a header "magic type covkind numNodes numS sw1 .. swS " and then
// one entry per node, "stream vqidx nodeId leftId rightId", the mean and,
// by the metric, the inverse variances or the inverse covariance (written
// column by column of its lower triangle), each as " %e" numbers. The
// writer numbers the nodes of each stream depth first from 1, as HTK's
// StoreVQTab does whatever ids the table was read with.
#pragma once
#include <string>

#include "htkio/vq/vq_codebook.h"

namespace ghtk {

// Reads the codebook text of `origin`; with magic != 0 the file's magic
// must equal it. HtkErrors as HTK: 6150 a number cannot be read, 6151 a
// header number out of range, 6170 wrong magic, 6172 bad covariance kind,
// 6173 a node id the tree names is missing.
VqCodebook parse_vq_codebook(const std::string& text, const std::string& origin, int magic);
// The file: an unreadable one gives HTK's 5010 "InitSource: Cannot open
// source file" within 6110 "LoadVQTab: Can't open file".
VqCodebook read_vq_codebook(const std::string& path, int magic);

// The exact text StoreVQTab writes.
std::string format_vq_codebook(const VqCodebook& cb);
// HVQ's PrintVQTab listing of the table as stored in `name`.
std::string describe_vq_codebook(const VqCodebook& cb, const std::string& name);
// Written atomically; 6111 "StoreVQTab: cannot create file" on failure.
void write_vq_codebook(const std::string& path, const VqCodebook& cb);

}  // namespace ghtk
