// Waveform sources in the parameter layer, as HParm's wave channel: files
// of a waveform SOURCEFORMAT (WAV, NIST, TIMIT, NOHEAD, ALIEN, libsndfile's)
// read through htkio/wave, and any waveform source (HTK WAVEFORM files too)
// coded to the target kind's statics with _0/_E through htkio/coding. The
// rest of the target's qualifiers (_D _A _T _Z _N) are then added as for a
// parameter file.
#pragma once
#include <string>

#include "htkio/base/config.h"
#include "htkio/base/error.h"
#include "htkio/base/report.h"
#include "htkio/parm/extname.h"
#include "htkio/parm/parm.h"

namespace ghtk {

// Reads a waveform file (format as SOURCEFORMAT names it) as a WAVEFORM
// source: one column of samples, the header's sample period unless
// SOURCERATE sets it, a "[s,e]" extended name selecting samples s..e.
// Errors: 6210 cannot open / segment outside the file, 6230 no sample
// period, 6320 SOURCEKIND not WAVEFORM, and decode_waveform's.
ParmSource read_waveform_source(const ExtName& file, const std::string& format,
                                const Config& cfg);

// HTK reports a data file that cannot be opened (a parameter file, HWave's
// OpenWaveInput failing, but for 6210, or OpenAsChannel refusing the source
// kind) through its callers' frames; true for such an error.
bool is_buffer_open_failure(const HtkError& e);
// Adds the frames HParm's buffer puts on such a failure (OpenAsChannel 6313,
// OpenBuffer 6316) unless it has them; the tool adds its own.
HtkError& add_buffer_frames(HtkError& e);

// Codes a WAVEFORM source into `target`'s base kind with its _0 and _E
// (HParm's ConvertFrame over the file, then ENORMALISE). The frames have
// kind base|_0|_E and the TARGETRATE period. Errors: 6320 a target that is
// no parameter kind, 6321 a kind HTK cannot code, CodingOptions' 6371.
// HTK's warnings about the configuration go to rep when given.
Observations code_waveform(const ParmSource& src, ParmKind target, const Config& cfg,
                           Reporter* rep = nullptr);

}  // namespace ghtk
