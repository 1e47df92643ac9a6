#include "grasp/capture_io.h"

#include <filesystem>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"

namespace ghtk::grasp {

std::string csv_header() {
  std::string h;
  for (int i = 0; i < kChannels; ++i) {
    if (i) h += ',';
    h += channel_names()[i];
  }
  return h + "\n";
}

std::string capture_csv(const Capture& c) {
  std::string out = csv_header();
  out.reserve(out.size() + c.frames.size() * kChannels * 8);
  char buf[32];
  for (const Frame& f : c.frames) {
    for (int i = 0; i < kChannels; ++i) {
      // Angles to 1e-5 rad, pressures to 1e-3 psi: finer than the sensors.
      int n = std::snprintf(buf, sizeof buf, i < kAngles ? "%.5f" : "%.3f", f[i]);
      if (i) out += ',';
      out.append(buf, n);
    }
    out += '\n';
  }
  return out;
}

std::string labels_mlf(const std::vector<Capture>& captures) {
  std::string out = "#!MLF!#\n";
  for (const Capture& c : captures) {
    out += "\"*/" + c.name + ".lab\"\n";
    for (const Segment& s : c.labels)
      out += strf("%lld %lld %s\n", s.start * 100000LL, s.end * 100000LL, s.label.c_str());
    out += ".\n";
  }
  return out;
}

void write_corpus(const std::string& dir, const std::vector<Capture>& captures) {
  std::error_code ec;
  std::filesystem::create_directories(join_path(dir, "csv"), ec);
  if (ec) raise(5010, "WriteCorpus: Cannot create directory " + join_path(dir, "csv"));
  std::string train, test;
  for (const Capture& c : captures) {
    std::string rel = join_path(join_path(dir, "csv"), c.name + ".csv");
    write_file_atomic(rel, capture_csv(c));
    (c.train ? train : test) += rel + "\n";
  }
  write_file_atomic(join_path(dir, "ref.mlf"), labels_mlf(captures));
  write_file_atomic(join_path(dir, "train.scp"), train);
  write_file_atomic(join_path(dir, "test.scp"), test);
}

}  // namespace ghtk::grasp
