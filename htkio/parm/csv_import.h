// Import of glove captures written as text/CSV frames into USER parameter
// data (our extension of HTK's SOURCEFORMAT, used by HCopy).
//
// Configuration (module HPARM, or global):
//   SOURCEFORMAT = CSV     read the source as text frames, one frame a line
//   CSVCOLUMNS = "0-15 16-31 max(16-31)"
//                          output features from 0-based input columns, in
//                          order: "a" one column, "a-b" a range, "max(a-b)"
//                          (also "max(a b-c ...)") the maximum of those
//                          columns as one feature. Unset: every column.
//   CSVHEADER = T|F        skip / keep the first line. Unset: the first line
//                          is skipped when it is not all numbers.
//   SOURCERATE = 100000    sample period in 100 ns units (default 100 Hz).
// Fields are separated by commas, semicolons, tabs or spaces (decided from
// the first data line). Empty lines are ignored. Every data line must have
// the same number of fields, all numeric; otherwise HtkError 6313 names the
// file and line. The frames form a USER source; "name[s,e]" segments apply.
#pragma once
#include <string>
#include <vector>

#include "htkio/base/config.h"
#include "htkio/parm/extname.h"
#include "htkio/parm/parm.h"

namespace ghtk {

// One output feature: the maximum over `columns` (a single column for a
// plain feature).
struct CsvFeature {
  std::vector<int> columns;
  bool is_max = false;
};

// Parses a CSVCOLUMNS spec; throws HtkError 6313 on a malformed spec.
std::vector<CsvFeature> parse_csv_columns(const std::string& spec);

// Reads a CSV capture as a USER source (see above).
ParmSource import_csv(const ExtName& file, const Config& cfg);

}  // namespace ghtk
