#include "tools/hdman.h"

#include <memory>
#include <optional>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"
#include "htkio/dict/dict_word_edit.h"

namespace ghtk {
namespace {

// HTK's MakeFN: the name in dir (when given) or where it stands.
std::string script_path(const std::string& name, const std::string& dir) {
  return dir.empty() ? name : join_path(dir, base_name(name));
}

// An output HDMan creates before it reads anything: a failure is its 1411.
std::unique_ptr<AtomicFile> create_output(const std::string& path, const std::string& what) {
  try {
    return std::make_unique<AtomicFile>(path, 1411);
  } catch (const HtkError&) {
    raise(1411, what + path);
  }
}

// ReadScript: a missing script is no script (logged, when logging).
DictScript load_script(const std::string& path, bool is_input, std::string* log, Reporter& rep) {
  if (!file_exists(path)) {
    if (log) *log += "WARNING: no script file " + path + "\n";
    return {};
  }
  DictScript s = parse_dict_script(read_source_file(path, 1410, "ReadScript: Can't open file"), path,
                                   is_input);
  if (rep.tracing(kDictScripts)) rep.print(describe_dict_script(s, path));
  return s;
}

class HDManRun {
 public:
  HDManRun(const HDManJob& job, Reporter& rep) : job_(job), rep_(rep) {}

  void run() {
    DictMergeOptions mo = job_.merge;
    open_outputs(mo);
    const std::string global =
        script_path(job_.global_script.empty() ? "global.ded" : job_.global_script, job_.script_dir);
    if (!mo.null_output)
      dict_file_ = create_output(job_.out_dict, "CreateBuffer: cannot create dictionary file ");
    DictScript gs = load_script(global, false, log_ptr(), rep_);
    if (rep_.tracing(kDictTop)) rep_.printf("Output dictionary %s opened \n", job_.out_dict.c_str());
    std::vector<std::pair<std::unique_ptr<DictSource>, DictScript>> sources;
    for (size_t i = 0; i < job_.sources.size(); ++i) sources.push_back(open_source(i));
    load_lists(mo);
    DictMerger merger(mo, job_.out_dict, std::move(gs));
    for (auto& [src, script] : sources) merger.add_source(std::move(src), std::move(script));
    merger.run(rep_);
    finish(merger);
  }

 private:
  std::string* log_ptr() { return log_file_ ? &log_ : nullptr; }

  // -l and -n: HDMan creates them as it reads its options.
  void open_outputs(DictMergeOptions& mo) {
    if (!job_.log_file.empty()) log_file_ = create_output(job_.log_file, "HDMan: Cannot create log file ");
    if (!job_.phone_list_file.empty())
      phones_file_ = create_output(job_.phone_list_file, "HDMan: Cannot create new phone file ");
    mo.logging = log_file_ != nullptr;
    mo.phone_list = phones_file_ != nullptr;
  }

  // -w and -p, read after the dictionaries are opened.
  void load_lists(DictMergeOptions& mo) {
    if (!job_.word_list_file.empty())
      mo.word_list = read_word_column(
          read_source_file(job_.word_list_file, 1410, "LoadWordList: Can't open file"), job_.word_list_file);
    if (job_.defined_phones_file.empty()) return;
    if (rep_.tracing(kDictNewPhones))
      rep_.printf("Loading predefined phones from file %s\n", job_.defined_phones_file.c_str());
    mo.defined_phones = read_word_column(
        read_source_file(job_.defined_phones_file, 1410, "LoadPhoneList: Can't open file"),
        job_.defined_phones_file);
  }

  std::pair<std::unique_ptr<DictSource>, DictScript> open_source(size_t i) {
    const std::string& path = job_.sources[i];
    std::string text = read_source_file(path, 1410, "CreateBuffer: Can't open file");
    DictScript script = load_script(script_path(path + ".ded", job_.script_dir), true, log_ptr(), rep_);
    DictSourceOptions so;
    so.comment_chars = job_.comment_chars;
    so.boundary = job_.merge.boundary;
    auto skip = job_.head_skip.find(static_cast<int>(i) + 1);
    so.head_skip = skip == job_.head_skip.end() ? 0 : skip->second;
    so.raw = script.raw_input;
    so.input_case = script.input_case;
    auto src = std::make_unique<DictSource>(std::move(text), path, so);
    if (rep_.tracing(kDictTop)) rep_.printf("Source dictionary %s opened \n", path.c_str());
    return {std::move(src), std::move(script)};
  }

  void finish(const DictMerger& m) {
    if (dict_file_) {
      dict_file_->write(m.dictionary());
      dict_file_->commit();
    }
    if (phones_file_) {
      phones_file_->write(m.phone_list());
      phones_file_->commit();
    }
    if (log_file_) {
      log_file_->write(log_ + m.log_lines() + m.log_summary());
      log_file_->commit();
    }
  }

  const HDManJob& job_;
  Reporter& rep_;
  std::unique_ptr<AtomicFile> log_file_, phones_file_, dict_file_;
  std::string log_;  // the log's lines before merging (missing scripts)
};

}  // namespace

void run_hdman(const HDManJob& job, Reporter& rep) { HDManRun(job, rep).run(); }

}  // namespace ghtk
