// Vector quantised observations (HParm's _V qualifier): a target kind with
// _V has the codebook named by VQTABLE attached, and each observation gets
// one VQ symbol per stream besides its vectors. HCopy's SAVEASVQ keeps only
// the symbols, as a DISCRETE file.
#pragma once
#include <string>

#include "htkio/base/config.h"
#include "htkio/parm/parm.h"
#include "htkio/parm/parm_obs.h"
#include "htkio/vq/vq_codebook.h"

namespace ghtk {

// The codebook for target kind tgt (which has _V): VQTABLE, whose magic
// must be tgt without _V. HtkErrors as HParm's ReadChanFiles: 6350 (twice,
// "ReadChanFiles: No VQ Table Given in Configuration" within "InitParm:
// ReadChanFiles failed") when VQTABLE is not set; the codebook reader's
// 6110 / 6150.. / 6170 otherwise.
VqCodebook load_target_codebook(const Config& cfg, ParmKind tgt);

// load_target_codebook as a tool's InitParm reports it: the 6350 failure
// ends in (init_code, "<tool>: InitParm failed"); the reader's errors are
// fatal at once, without it. No codebook (empty streams) when the
// configured TARGETKIND has no _V.
VqCodebook load_tool_codebook(const Config& cfg, int init_code, const std::string& tool);

// The symbols of every row of a converted table (its rows may still hold
// an _N energy) split into the streams of L: a DISCRETE table of one
// column per stream (kind DISCRETE, with _N if the table's kind has it).
// HtkError 6174 when a stream does not fit the codebook.
Observations quantise_table(const Observations& table, const StreamLayout& L,
                            const VqCodebook& cb);

}  // namespace ghtk
