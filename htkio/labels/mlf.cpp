// Master label files: loading the pattern table, finding a label file's
// entry the way HTK's HLabel searches (immediate entries, "->" and "=>"
// subdirectories, then the file itself), and writing output MLFs.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <fstream>
#include <string_view>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"
#include "htkio/labels/label.h"

namespace ghtk {

namespace {

enum class EntryType : uint8_t { Immediate, Simple, Full };
// Fixed: whole name compared; AnyPath: "*/name" compared with the last path
// component; General: '*' and '?' matching on the whole name.
enum class PatType : uint8_t { General, Fixed, AnyPath };

// An MLF entry, kept small: its name lives in the store's name arena and an
// immediate entry's labels stay in the MLF file until they are needed (as
// in HTK), so memory grows by a few dozen bytes per entry, not by the MLF.
struct Entry {
  uint32_t name_at = 0, name_len = 0;  // the name as written, in the arena
  EntryType type = EntryType::Immediate;
  PatType pat_type = PatType::General;
  uint32_t mlf = 0;          // Immediate: which MLF, the body's bytes and first line;
  uint32_t subdir = 0;       // Simple/Full: index into the subdirectories
  uint64_t begin = 0, end = 0;
  int32_t first_line = 0;
};

PatType classify(const std::string& s) {
  if (s.find('?') != std::string::npos) return PatType::General;
  if (s.find('*') == std::string::npos) return PatType::Fixed;
  if (s.size() <= 2 || s[0] != '*' || s[1] != '/') return PatType::General;
  return s.find('*', 2) == std::string::npos ? PatType::AnyPath : PatType::General;
}

// The first quoted string of a line: positions of its two quotes.
bool find_quoted(const std::string& s, size_t from, size_t& open, size_t& close) {
  open = s.find('"', from);
  if (open == std::string::npos || open + 1 >= s.size()) return false;
  close = s.find('"', open + 1);
  return close != std::string::npos;
}

bool header_ok(std::string line) {
  std::string_view t = trim(line);
  return t == "#!MLF!#";
}

bool is_dot_line(std::string_view line) {
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line == ".";
}

bool rmatch(const char* s, const char* p, size_t slen, size_t minplen, size_t stars) {
  if (slen == 0 && minplen == 0) return true;
  if (stars == 0 && minplen != slen) return false;
  if (minplen > slen) return false;
  if (*p == '*')
    return rmatch(s + 1, p + 1, slen - 1, minplen, stars - 1) ||
           rmatch(s, p + 1, slen, minplen, stars - 1) || rmatch(s + 1, p, slen - 1, minplen, stars);
  if (*p == *s || *p == '?') return rmatch(s + 1, p + 1, slen - 1, minplen - 1, stars);
  return false;
}

bool sp_rmatch(const char* s, const char* p, std::string& spk, size_t slen, size_t minplen,
               size_t stars) {
  if (slen == 0 && minplen == 0) return true;
  if ((stars == 0 && minplen != slen) || minplen > slen) return false;
  if (*p == '*')
    return sp_rmatch(s + 1, p, spk, slen - 1, minplen, stars) ||
           sp_rmatch(s, p + 1, spk, slen, minplen, stars - 1) ||
           sp_rmatch(s + 1, p + 1, spk, slen - 1, minplen, stars - 1);
  if (*p == '%') {
    size_t keep = spk.size();
    spk += *s;
    if (sp_rmatch(s + 1, p + 1, spk, slen - 1, minplen - 1, stars)) return true;
    spk.resize(keep);
    return false;
  }
  if (*p == *s || *p == '?') return sp_rmatch(s + 1, p + 1, spk, slen - 1, minplen - 1, stars);
  return false;
}

}  // namespace

bool pattern_match(const std::string& s, const std::string& pattern) {
  size_t stars = 0, minplen = 0;
  for (char c : pattern) (c == '*' ? stars : minplen)++;
  return rmatch(s.c_str(), pattern.c_str(), s.size(), minplen, stars);
}

bool mask_match(const std::string& mask, const std::string& s, std::string* speaker) {
  size_t stars = 0, minplen = 0;
  for (char c : mask) (c == '*' ? stars : minplen)++;
  std::string spk;
  if (!sp_rmatch(s.c_str(), mask.c_str(), spk, s.size(), minplen, stars)) return false;
  if (speaker) *speaker = spk;
  return true;
}

struct LabelStore::Impl {
  std::vector<std::string> paths;
  std::vector<std::string> subdirs;
  std::string names;  // every entry's name as written, end to end
  std::vector<Entry> entries;
  std::string label_dir;
  std::string label_ext = "lab";
  // HTK checks the entry after the last immediate hit before searching
  // from the top, which decides between duplicate patterns.
  mutable std::atomic<size_t> cursor{SIZE_MAX};
  // General patterns (tried one by one), and the fixed and "*/" entries
  // sorted by (pattern, entry) for lookup by name.
  std::vector<uint32_t> general, by_pattern;

  std::string_view written(const Entry& e) const { return {names.data() + e.name_at, e.name_len}; }
  std::string_view pattern(const Entry& e) const {
    std::string_view w = written(e);
    return e.pat_type == PatType::AnyPath ? w.substr(2) : w;
  }
  // The key a name is looked up by for an entry of this pattern type.
  static std::string_view key(PatType t, const std::string& name, const std::string& last) {
    return t == PatType::AnyPath ? std::string_view(last) : std::string_view(name);
  }

  bool matches(const Entry& e, const std::string& name, const std::string& last) const {
    if (e.pat_type == PatType::General) return pattern_match(name, std::string(pattern(e)));
    return pattern(e) == key(e.pat_type, name, last);
  }

  // Subdirectory search: "->" tries subdir/name, "=>" also prefixes more
  // and more of the name's own path (subdir/d2/name, subdir/d1/d2/name...).
  std::string find_in_subdir(const Entry& e, const std::string& name) const {
    std::string path = name, tail;
    while (true) {
      size_t slash = path.rfind('/');
      std::string last = slash == std::string::npos ? path : path.substr(slash + 1);
      tail = tail.empty() ? last : last + "/" + tail;
      path = slash == std::string::npos ? "" : path.substr(0, slash);
      std::string tryspec = join_path(subdirs[e.subdir], tail);
      if (file_exists(tryspec)) return tryspec;
      if (e.type != EntryType::Full || path.empty()) return "";
    }
  }

  bool pattern_less(uint32_t a, uint32_t b) const {
    const Entry &x = entries[a], &y = entries[b];
    if (x.pat_type != y.pat_type) return x.pat_type < y.pat_type;
    const int c = pattern(x).compare(pattern(y));
    return c != 0 ? c < 0 : a < b;
  }

  // The fixed or "*/" entries whose pattern is key.
  void add_matching(PatType t, std::string_view key, std::vector<size_t>& out) const {
    auto it = std::lower_bound(by_pattern.begin(), by_pattern.end(), 0u, [&](uint32_t i, uint32_t) {
      const Entry& e = entries[i];
      return e.pat_type != t ? e.pat_type < t : pattern(e) < key;
    });
    for (; it != by_pattern.end() && entries[*it].pat_type == t && pattern(entries[*it]) == key; ++it)
      out.push_back(*it);
  }

  // Entries that may match, in file order: fixed and "*/" patterns looked
  // up by name, general patterns all (they are tried one by one anyway).
  std::vector<size_t> candidates(const std::string& name, const std::string& last) const {
    std::vector<size_t> out(general.begin(), general.end());
    add_matching(PatType::Fixed, name, out);
    add_matching(PatType::AnyPath, last, out);
    std::sort(out.begin(), out.end());
    return out;
  }

  void add(Entry e, const std::string& name) {
    e.name_at = static_cast<uint32_t>(names.size());
    e.name_len = static_cast<uint32_t>(name.size());
    names += name;
    entries.push_back(e);
  }

  void rebuild_index() {
    general.clear();
    by_pattern.clear();
    for (uint32_t i = 0; i < entries.size(); ++i)
      (entries[i].pat_type == PatType::General ? general : by_pattern).push_back(i);
    std::sort(by_pattern.begin(), by_pattern.end(), [&](uint32_t a, uint32_t b) { return pattern_less(a, b); });
  }

  // Returns the entry index (immediate) or sets file (subdir or direct).
  // Returns false when nothing is found.
  bool find(const std::string& name, size_t& entry, std::string& file) const {
    size_t slash = name.rfind('/');
    std::string last = slash == std::string::npos ? name : name.substr(slash + 1);
    auto try_entry = [&](size_t i) {
      const Entry& e = entries[i];
      if (!matches(e, name, last)) return false;
      if (e.type == EntryType::Immediate) {
        entry = i;
        file.clear();
        cursor = i + 1 < entries.size() ? i + 1 : SIZE_MAX;
        return true;
      }
      entry = SIZE_MAX;
      file = find_in_subdir(e, name);
      return !file.empty();
    };
    size_t q = cursor.load();
    if (q != SIZE_MAX && q < entries.size()) {
      if (try_entry(q)) return true;
      cursor = SIZE_MAX;
    }
    for (size_t i : candidates(name, last))
      if (try_entry(i)) return true;
    entry = SIZE_MAX;
    file = name;
    return file_exists(name);
  }

  // An immediate entry's labels, read from its MLF.
  std::string body(const Entry& e) const {
    std::ifstream in(paths[e.mlf], std::ios::binary);
    std::string text(e.end - e.begin, '\0');
    if (!in.seekg(static_cast<std::streamoff>(e.begin)) || !in.read(text.data(), static_cast<std::streamsize>(text.size())))
      raise(6510, "LOpen: Cannot read entry \"" + std::string(written(e)) + "\" of MLF " + paths[e.mlf] +
                      " (the file has changed since it was loaded)");
    return text;
  }
};

LabelStore::LabelStore() : impl_(std::make_unique<Impl>()) {}
LabelStore::~LabelStore() = default;

void LabelStore::add_mlf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) raise(6510, "LoadMasterFile: cannot open MLF " + path);
  if (in.peek() == std::ifstream::traits_type::eof())
    raise(6513, "LoadMasterFile: MLF file " + path + " is empty");
  const auto mlf = static_cast<uint32_t>(impl_->paths.size());
  const size_t first_added = impl_->entries.size(), first_subdir = impl_->subdirs.size(),
               first_name = impl_->names.size();
  uint64_t pos = 0;
  int line_no = 0;
  bool in_entry = false;
  auto where = [&] { return strf("line %d of %s", line_no, path.c_str()); };
  auto undo = [&] {  // a failed MLF leaves the store as it was
    impl_->names.resize(first_name);
    impl_->entries.resize(first_added);
    impl_->subdirs.resize(first_subdir);
  };
  try {
    for (std::string line; std::getline(in, line);) {
      const bool last_line = in.eof();  // no line end after it
      const uint64_t next = pos + line.size() + (last_line ? 0 : 1);
      ++line_no;
      if (line_no == 1) {
        if (!header_ok(line)) raise(6551, "LoadMasterFile: MLF file header is missing in " + path);
      } else if (in_entry) {
        if (is_dot_line(line)) {
          // A final "." without a line end ends the table entry, but HTK's
          // label reader then takes it as a label named ".".
          impl_->entries.back().end = last_line && line == "." ? next : pos;
          in_entry = false;
        }
      } else {
        size_t open, close;
        if (find_quoted(line, 0, open, close)) {
          Entry e;
          const std::string name = line.substr(open + 1, close - open - 1);
          size_t gt = close + 2 < line.size() ? line.find('>', close + 2) : std::string::npos;
          if (gt != std::string::npos && (line[gt - 1] == '-' || line[gt - 1] == '=')) {
            e.type = line[gt - 1] == '-' ? EntryType::Simple : EntryType::Full;
            size_t dopen, dclose;
            if (!find_quoted(line, gt + 1, dopen, dclose))
              raise(6551, "LoadMasterFile: Missing subdir in MLF (" + where() + ")");
            e.subdir = static_cast<uint32_t>(impl_->subdirs.size());
            impl_->subdirs.push_back(line.substr(dopen + 1, dclose - dopen - 1));
          } else {
            e.type = EntryType::Immediate;
            e.mlf = mlf;
            e.begin = next;
            e.first_line = line_no + 1;
            in_entry = true;
          }
          e.pat_type = classify(name);
          impl_->add(e, name);
        } else if (!trim(line).empty() && !is_dot_line(line)) {
          raise(6551, "LoadMasterFile: quoted pattern expected (" + where() + ")");
        }
      }
      pos = next;
    }
    // HTK reads a truncated last entry as if it ended there; it is a damaged
    // file (every MLF HTK writes or ships ends its entries with ".").
    if (in_entry)
      raise(6551, strf("LoadMasterFile: entry \"%s\" at line %d of %s has no terminating \".\"",
                       std::string(impl_->written(impl_->entries.back())).c_str(),
                       impl_->entries.back().first_line - 1, path.c_str()));
  } catch (...) {
    undo();
    throw;
  }
  impl_->paths.push_back(path);
  impl_->rebuild_index();
}

void LabelStore::set_label_dir(const std::string& dir) { impl_->label_dir = dir; }
void LabelStore::set_label_ext(const std::string& ext) { impl_->label_ext = ext; }
void LabelStore::set_format(const std::string& fmt) {
  options_.source_format = label_format_from_string(fmt);
}
size_t LabelStore::num_mlfs() const { return impl_->paths.size(); }

std::string LabelStore::label_name_for(const std::string& data_file) const {
  std::string dir = impl_->label_dir.empty() ? dir_of(data_file) : impl_->label_dir;
  std::string name = join_path(dir, strip_extension(base_name(data_file)));
  if (!impl_->label_ext.empty()) name += "." + impl_->label_ext;
  return name;
}

Transcription LabelStore::load_for(const std::string& data_file) const {
  return load(label_name_for(data_file));
}

Transcription LabelStore::load(const std::string& label_name) const {
  return load(label_name, options_.source_format);
}

Transcription LabelStore::load(const std::string& label_name, LabelFormat format) const {
  LabelOptions opts = options_;
  opts.source_format = format;
  size_t entry;
  std::string file;
  if (!impl_->find(label_name, entry, file)) {
    // HTK names only the file; GraspHTK adds the MLFs it searched first.
    std::string searched;
    for (const std::string& p : impl_->paths) searched += (searched.empty() ? "" : ", ") + p;
    raise(6510, "LOpen: Unable to open label file " + label_name +
                    (searched.empty() ? "" : " (no entry in " + searched + ")"));
  }
  bool dot_ends = !impl_->entries.empty();
  if (entry != SIZE_MAX) {
    const Entry& e = impl_->entries[entry];
    return parse_label_text(impl_->body(e), impl_->paths[e.mlf], opts, e.first_line, dot_ends);
  }
  return parse_label_text(read_file(file, 6510, "LOpen"), file, opts, 1, dot_ends);
}

bool LabelStore::has(const std::string& data_file) const {
  return has_label(label_name_for(data_file));
}

bool LabelStore::has_label(const std::string& label_name) const {
  size_t entry;
  std::string file;
  return impl_->find(label_name, entry, file);
}

std::vector<std::string> LabelStore::entry_patterns(size_t mlf_index) const {
  std::vector<std::string> out;
  for (const Entry& e : impl_->entries)
    if (e.type == EntryType::Immediate && e.mlf == mlf_index) out.emplace_back(impl_->pattern(e));
  return out;
}

std::vector<std::string> LabelStore::entry_names(size_t mlf_index) const {
  std::vector<std::string> out;
  for (const Entry& e : impl_->entries)
    if (e.type == EntryType::Immediate && e.mlf == mlf_index) out.emplace_back(impl_->written(e));
  return out;
}

bool is_mlf_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  char buf[1024];
  bool ok = std::fgets(buf, sizeof buf, f) != nullptr && header_ok(buf);
  std::fclose(f);
  return ok;
}

MlfWriter::MlfWriter(const std::string& path, const LabelOptions& options) : options_(options) {
  try {
    file_ = std::make_unique<AtomicFile>(path, 6511, "SaveToMasterfile: Unable to create MLF file");
    file_->write("#!MLF!#\n");
  } catch (const HtkError& e) {
    open_error_ = e;
    file_.reset();
  }
}

MlfWriter::~MlfWriter() = default;

void MlfWriter::add(const std::string& entry_name, const Transcription& t) {
  if (options_.target_format != LabelFormat::HTK)
    raise(6572, std::string("LSave: cant save to MLF in ") +
                    (options_.target_format == LabelFormat::ESPS ? "ESPS" : "TIMIT") + " format");
  if (!file_) return;
  file_->write("\"" + entry_name + "\"\n" + format_label_text(t, options_) + ".\n");
}

void MlfWriter::commit() {
  if (committed_) return;
  if (open_error_) throw *open_error_;
  file_->commit();
  committed_ = true;
}

}  // namespace ghtk
