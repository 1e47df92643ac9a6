// Label files and MLFs as Python lists of (start, end, name[, score])
// tuples (times in 100 ns units, None where a file gives none; the score
// only where the file has one), first alternative only, as HTK's tools
// use them.
#include <string>

#include "htkio/base/error.h"
#include "htkio/labels/label.h"
#include "python/bindings.h"

namespace ghtk::py {

namespace {

pb::object time_of(int64_t t) { return t < 0 ? pb::none() : pb::object(pb::int_(t)); }

pb::list label_tuples(const Transcription& t) {
  pb::list out;
  if (t.alternatives.empty()) return out;
  for (const Label& l : t.first().labels) {
    if (l.score)
      out.append(pb::make_tuple(time_of(l.start), time_of(l.end), l.name, *l.score));
    else
      out.append(pb::make_tuple(time_of(l.start), time_of(l.end), l.name));
  }
  return out;
}

// The inverse of label_tuples. HtkError 6550 for an item that is not
// (start, end, name[, score]).
Transcription transcription_from(const pb::iterable& labels) {
  LabelList list;
  for (const pb::handle& item : labels) {
    const pb::tuple t = pb::reinterpret_borrow<pb::object>(item).cast<pb::tuple>();
    if (t.size() != 3 && t.size() != 4)
      raise(6550, "transcription_from: a label is (start, end, name[, score])");
    Label l;
    l.start = t[0].is_none() ? -1 : t[0].cast<int64_t>();
    l.end = t[1].is_none() ? -1 : t[1].cast<int64_t>();
    l.name = t[2].cast<std::string>();
    if (t.size() == 4) l.score = t[3].cast<double>();
    list.labels.push_back(std::move(l));
  }
  Transcription tr;
  tr.alternatives.push_back(std::move(list));
  return tr;
}

pb::dict read_mlf(const std::string& path) {
  LabelStore store;
  store.add_mlf(path);
  pb::dict out;
  for (const std::string& name : store.entry_names(0))
    if (!out.contains(name)) out[pb::str(name)] = label_tuples(store.load(name));
  return out;
}

void write_mlf(const std::string& path, const pb::dict& entries) {
  MlfWriter w(path);
  for (const auto& [name, labels] : entries)
    w.add(name.cast<std::string>(), transcription_from(labels.cast<pb::iterable>()));
  w.commit();
}

}  // namespace

void bind_labels(pb::module_& m) {
  m.def(
      "read_labels",
      [](const std::string& path) {
        LabelStore store;
        return label_tuples(store.load(path));
      },
      pb::arg("path"), "Reads an HTK label file: [(start, end, name[, score]), ...].");
  m.def(
      "write_labels",
      [](const std::string& path, const pb::iterable& labels) {
        write_label_file(path, transcription_from(labels));
      },
      pb::arg("path"), pb::arg("labels"), "Writes an HTK label file.");
  m.def("read_mlf", &read_mlf, pb::arg("path"),
        "Reads an MLF's entries: {entry name as written: [(start, end, name[, score]), ...]}.");
  m.def("write_mlf", &write_mlf, pb::arg("path"), pb::arg("entries"),
        "Writes an MLF as HVite does from {entry name: labels}.");
}

}  // namespace ghtk::py
