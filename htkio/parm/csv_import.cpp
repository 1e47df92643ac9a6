#include "htkio/parm/csv_import.h"

#include <algorithm>
#include <cmath>
#include <cctype>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

[[noreturn]] void bad_spec(const std::string& spec, const std::string& why) {
  raise(6313, "ImportCSV: bad CSVCOLUMNS \"" + spec + "\": " + why);
}

// "a" or "a-b" appended to cols.
void add_range(const std::string& tok, const std::string& spec, std::vector<int>& cols) {
  size_t dash = tok.find('-', 1);
  auto lo = parse_long(tok.substr(0, dash));
  auto hi = dash == std::string::npos ? lo : parse_long(tok.substr(dash + 1));
  if (!lo || !hi || *lo < 0 || *hi < *lo) bad_spec(spec, "'" + tok + "' is not a column or range");
  for (long c = *lo; c <= *hi; ++c) cols.push_back(static_cast<int>(c));
}

std::vector<std::string> split_fields(const std::string& line, char sep) {
  if (sep == ' ') return split_ws(line);
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    size_t p = line.find(sep, start);
    out.emplace_back(trim(std::string_view(line).substr(start, p - start)));
    if (p == std::string::npos) break;
    start = p + 1;
  }
  return out;
}

bool all_numeric(const std::vector<std::string>& fields) {
  for (const auto& f : fields)
    if (!parse_double(f)) return false;
  return !fields.empty();
}

}  // namespace

std::vector<CsvFeature> parse_csv_columns(const std::string& spec) {
  std::vector<CsvFeature> feats;
  // Commas separate like spaces, inside max(...) too.
  std::string s;
  int depth = 0;
  for (char c : spec) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (depth < 0 || depth > 1) bad_spec(spec, "unbalanced parentheses");
    s += c == ',' ? ' ' : c;
  }
  if (depth != 0) bad_spec(spec, "unbalanced parentheses");
  size_t pos = 0;
  while (pos < s.size()) {
    while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
    if (pos >= s.size()) break;
    if (to_upper(s.substr(pos, 4)) == "MAX(") {
      size_t close = s.find(')', pos);
      CsvFeature f;
      f.is_max = true;
      for (const auto& tok : split_ws(s.substr(pos + 4, close - pos - 4))) add_range(tok, spec, f.columns);
      if (f.columns.empty()) bad_spec(spec, "empty max()");
      feats.push_back(f);
      pos = close + 1;
    } else {
      size_t end = pos;
      while (end < s.size() && !std::isspace(static_cast<unsigned char>(s[end]))) ++end;
      std::vector<int> cols;
      add_range(s.substr(pos, end - pos), spec, cols);
      for (int c : cols) feats.push_back(CsvFeature{{c}, false});
      pos = end;
    }
  }
  if (feats.empty()) bad_spec(spec, "no columns");
  return feats;
}

ParmSource import_csv(const ExtName& x, const Config& cfg) {
  const std::string text = [&] {
    try {
      return read_file(x.physical, 6310, "ImportCSV");
    } catch (const HtkError&) {
      raise(6310, "ImportCSV: cannot open CSV File " + x.logical);
    }
  }();
  const std::string fname = x.logical;
  double rate = cfg.float_or("HPARM", "SOURCERATE", 100000.0);
  if (!(rate >= 1.0 && rate <= 1000000.0))
    raise(6313, strf("ImportCSV: SOURCERATE %g out of range for File %s", rate, fname.c_str()));
  auto header_opt = cfg.get_bool("HPARM", "CSVHEADER");
  auto spec = cfg.get_string("HPARM", "CSVCOLUMNS");
  std::vector<CsvFeature> feats;
  if (spec) feats = parse_csv_columns(*spec);

  std::vector<float> values;
  char sep = 0;
  size_t ncols = 0;
  int max_col = -1;
  for (const auto& f : feats)
    for (int c : f.columns) max_col = std::max(max_col, c);
  bool first_line = true;
  long rows = 0;
  size_t pos = 0;
  for (long lineno = 1; pos < text.size(); ++lineno) {
    size_t nl = text.find('\n', pos);
    std::string line = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    pos = nl == std::string::npos ? text.size() : nl + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    if (sep == 0)
      sep = line.find(',') != std::string::npos   ? ','
            : line.find(';') != std::string::npos ? ';'
            : line.find('\t') != std::string::npos ? '\t'
                                                   : ' ';
    std::vector<std::string> fields = split_fields(line, sep);
    if (first_line) {
      first_line = false;
      bool skip = header_opt ? *header_opt : !all_numeric(fields);
      if (skip) {
        sep = 0;  // the data may use another separator than the header
        continue;
      }
    }
    if (ncols == 0) {
      ncols = fields.size();
      if (feats.empty())
        for (size_t c = 0; c < ncols; ++c) feats.push_back(CsvFeature{{int(c)}, false});
      if (max_col >= int(ncols))
        raise(6313, strf("ImportCSV: CSVCOLUMNS uses column %d but line %ld of File %s has %zu "
                         "columns",
                         max_col, lineno, fname.c_str(), ncols));
    } else if (fields.size() != ncols) {
      raise(6313, strf("ImportCSV: line %ld of File %s has %zu columns, expected %zu", lineno,
                       fname.c_str(), fields.size(), ncols));
    }
    std::vector<double> row(ncols);
    for (size_t c = 0; c < ncols; ++c) {
      auto v = parse_double(fields[c]);
      if (!v || !std::isfinite(*v))
        raise(6313, strf("ImportCSV: line %ld column %zu of File %s is not a number: '%s'", lineno,
                         c, fname.c_str(), fields[c].c_str()));
      row[c] = *v;
    }
    for (const auto& f : feats) {
      double m = row[f.columns[0]];
      for (int c : f.columns) m = std::max(m, row[c]);
      values.push_back(static_cast<float>(m));
    }
    ++rows;
  }
  if (rows == 0) raise(6313, "ImportCSV: no data lines in File " + fname);

  long first = 0, n = rows;
  if (x.has_segment()) {
    long last = x.end < 0 ? rows - 1 : x.end;
    if (x.start > last || last >= rows)
      raise(6313, strf("ImportCSV: EXF segment [%ld,%ld] is not within file %s (%ld samples)",
                       x.start, x.end, x.physical.c_str(), rows));
    first = x.start;
    n = last - first + 1;
  }
  const int dim = static_cast<int>(feats.size());
  ParmSource src;
  src.name = x.logical;
  src.format = "CSV";
  src.dim = dim;
  src.file_kind = USER;
  src.header.n_samples = static_cast<int32_t>(n);
  src.header.sample_period = static_cast<int32_t>(std::lround(rate));
  src.header.samp_size = static_cast<int16_t>(dim * 4);
  src.header.kind = USER;
  src.obs.kind = USER;
  src.obs.sample_period = src.header.sample_period;
  src.obs.data = Eigen::Map<FrameMatrix>(values.data() + size_t(first) * dim, n, dim);
  return src;
}

}  // namespace ghtk
