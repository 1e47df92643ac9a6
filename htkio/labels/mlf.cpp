// Master label files: loading the pattern table, finding a label file's
// entry the way HTK's HLabel searches (immediate entries, "->" and "=>"
// subdirectories, then the file itself), and writing output MLFs.
#include <algorithm>
#include <atomic>
#include <unordered_map>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"
#include "htkio/labels/label.h"

namespace ghtk {

namespace {

enum class EntryType { Immediate, Simple, Full };
// Fixed: whole name compared; AnyPath: "*/name" compared with the last path
// component; General: '*' and '?' matching on the whole name.
enum class PatType { General, Fixed, AnyPath };

struct Entry {
  EntryType type = EntryType::Immediate;
  PatType pat_type = PatType::General;
  std::string pattern;  // as compared (AnyPath without its "*/")
  std::string written;  // as written in the MLF
  std::string subdir;   // Simple/Full
  size_t mlf = 0;       // Immediate: which MLF, body offsets and first line
  size_t begin = 0, end = 0;
  int first_line = 0;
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
  std::vector<std::string> paths, texts;
  std::vector<Entry> entries;
  std::string label_dir;
  std::string label_ext = "lab";
  // HTK checks the entry after the last immediate hit before searching
  // from the top, which decides between duplicate patterns.
  mutable std::atomic<size_t> cursor{SIZE_MAX};
  std::vector<size_t> general;
  std::unordered_map<std::string, std::vector<size_t>> fixed, any_path;

  bool matches(const Entry& e, const std::string& name, const std::string& last) const {
    switch (e.pat_type) {
      case PatType::General: return pattern_match(name, e.pattern);
      case PatType::AnyPath: return e.pattern == last;
      case PatType::Fixed: return e.pattern == name;
    }
    return false;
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
      std::string tryspec = join_path(e.subdir, tail);
      if (file_exists(tryspec)) return tryspec;
      if (e.type != EntryType::Full || path.empty()) return "";
    }
  }

  // Entries that may match, in file order: fixed and "*/" patterns looked
  // up by name, general patterns all (they are tried one by one anyway).
  std::vector<size_t> candidates(const std::string& name, const std::string& last) const {
    std::vector<size_t> out = general;
    auto add = [&](const std::unordered_map<std::string, std::vector<size_t>>& m,
                   const std::string& key) {
      auto it = m.find(key);
      if (it != m.end()) out.insert(out.end(), it->second.begin(), it->second.end());
    };
    add(fixed, name);
    add(any_path, last);
    std::sort(out.begin(), out.end());
    return out;
  }

  void index(size_t i) {
    const Entry& e = entries[i];
    switch (e.pat_type) {
      case PatType::General: general.push_back(i); break;
      case PatType::Fixed: fixed[e.pattern].push_back(i); break;
      case PatType::AnyPath: any_path[e.pattern].push_back(i); break;
    }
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
};

LabelStore::LabelStore() : impl_(std::make_unique<Impl>()) {}
LabelStore::~LabelStore() = default;

void LabelStore::add_mlf(const std::string& path) {
  std::string text = read_file(path, 6510, "LoadMasterFile", "cannot open MLF");
  if (text.empty()) raise(6513, "LoadMasterFile: MLF file " + path + " is empty");
  size_t mlf = impl_->texts.size();
  size_t pos = 0;
  int line_no = 0;
  bool in_entry = false;
  std::vector<Entry> added;
  auto where = [&] { return strf("line %d of %s", line_no, path.c_str()); };
  while (pos < text.size()) {
    size_t nl = text.find('\n', pos);
    size_t next = nl == std::string::npos ? text.size() : nl + 1;
    std::string line = text.substr(pos, next - pos);
    ++line_no;
    if (line_no == 1) {
      if (!header_ok(line)) raise(6551, "LoadMasterFile: MLF file header is missing in " + path);
    } else if (in_entry) {
      if (is_dot_line(line)) {
        // A final "." without a line end ends the table entry, but HTK's
        // label reader then takes it as a label named ".".
        added.back().end = next == text.size() && line == "." ? next : pos;
        in_entry = false;
      }
    } else {
      size_t open, close;
      if (find_quoted(line, 0, open, close)) {
        Entry e;
        e.written = line.substr(open + 1, close - open - 1);
        size_t gt = close + 2 < line.size() ? line.find('>', close + 2) : std::string::npos;
        if (gt != std::string::npos && (line[gt - 1] == '-' || line[gt - 1] == '=')) {
          e.type = line[gt - 1] == '-' ? EntryType::Simple : EntryType::Full;
          size_t dopen, dclose;
          if (!find_quoted(line, gt + 1, dopen, dclose))
            raise(6551, "LoadMasterFile: Missing subdir in MLF (" + where() + ")");
          e.subdir = line.substr(dopen + 1, dclose - dopen - 1);
        } else {
          e.type = EntryType::Immediate;
          e.mlf = mlf;
          e.begin = next;
          e.end = text.size();
          e.first_line = line_no + 1;
          in_entry = true;
        }
        e.pat_type = classify(e.written);
        e.pattern = e.pat_type == PatType::AnyPath ? e.written.substr(2) : e.written;
        added.push_back(std::move(e));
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
                     added.back().written.c_str(), added.back().first_line - 1, path.c_str()));
  impl_->paths.push_back(path);
  impl_->texts.push_back(std::move(text));
  for (Entry& e : added) {
    impl_->entries.push_back(std::move(e));
    impl_->index(impl_->entries.size() - 1);
  }
}

void LabelStore::set_label_dir(const std::string& dir) { impl_->label_dir = dir; }
void LabelStore::set_label_ext(const std::string& ext) { impl_->label_ext = ext; }
void LabelStore::set_format(const std::string& fmt) {
  options_.source_format = label_format_from_string(fmt);
}
size_t LabelStore::num_mlfs() const { return impl_->texts.size(); }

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
    const std::string& text = impl_->texts[e.mlf];
    return parse_label_text(text.substr(e.begin, e.end - e.begin), impl_->paths[e.mlf], opts,
                            e.first_line, dot_ends);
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
    if (e.type == EntryType::Immediate && e.mlf == mlf_index) out.push_back(e.pattern);
  return out;
}

std::vector<std::string> LabelStore::entry_names(size_t mlf_index) const {
  std::vector<std::string> out;
  for (const Entry& e : impl_->entries)
    if (e.type == EntryType::Immediate && e.mlf == mlf_index) out.push_back(e.written);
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

MlfWriter::MlfWriter(const std::string& path, const LabelOptions& options)
    : path_(path), options_(options), text_("#!MLF!#\n") {}

void MlfWriter::add(const std::string& entry_name, const Transcription& t) {
  if (options_.target_format != LabelFormat::HTK)
    raise(6572, std::string("LSave: cant save to MLF in ") +
                    (options_.target_format == LabelFormat::ESPS ? "ESPS" : "TIMIT") + " format");
  text_ += "\"" + entry_name + "\"\n";
  text_ += format_label_text(t, options_);
  text_ += ".\n";
}

void MlfWriter::commit() {
  if (committed_) return;
  write_file_atomic(path_, text_, 6511, "SaveToMasterfile: Unable to create MLF file");
  committed_ = true;
}

}  // namespace ghtk
