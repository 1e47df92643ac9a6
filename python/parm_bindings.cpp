// HTK parameter files as numpy arrays: read_parm (with conversion to the
// configuration's TARGETKIND, as every tool reads them) and write_parm (as
// HCopy writes: compression, CRC, byte order).
#include <string>
#include <vector>

#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parm.h"
#include "python/bindings.h"

namespace ghtk::py {

namespace {

// "USER_D_A" -> ["D", "A"].
std::vector<std::string> qualifiers(ParmKind kind) {
  const std::string name = kind_to_string(kind);
  std::vector<std::string> q;
  for (size_t at = name.find('_'); at != std::string::npos; at = name.find('_', at + 1))
    q.push_back(name.substr(at + 1, 1));
  return q;
}

}  // namespace

Observations observations_from(const FrameArray& data, ParmKind kind, int64_t period) {
  if (data.ndim() != 2)
    raise(6352, strf("observations_from: data must be frames x dim, not %d-dimensional",
                     static_cast<int>(data.ndim())));
  Observations obs;
  obs.kind = kind;
  obs.sample_period = period;
  obs.data = Eigen::Map<const FrameMatrix>(data.data(), data.shape(0), data.shape(1));
  return obs;
}

FrameArray frames_array(const FrameMatrix& data) {
  FrameArray a({data.rows(), data.cols()});
  std::copy(data.data(), data.data() + data.size(), a.mutable_data());
  return a;
}

void bind_parm(pb::module_& m) {
  pb::class_<Observations>(m, "Parm", "Frames of an HTK parameter file, as a tool reads them.")
      .def_property_readonly(
          "data", [](const Observations& o) { return frames_array(o.data); },
          "frames x dim float32 array (a copy)")
      .def_property_readonly(
          "kind", [](const Observations& o) { return kind_to_string(o.kind); },
          "parameter kind with its qualifiers, e.g. 'USER_D_A'")
      .def_property_readonly(
          "base_kind", [](const Observations& o) { return kind_to_string(base_kind(o.kind)); })
      .def_property_readonly(
          "qualifiers", [](const Observations& o) { return qualifiers(o.kind); },
          "qualifier letters, e.g. ['D', 'A']")
      .def_readonly("period", &Observations::sample_period, "sample period in 100 ns units")
      .def_property_readonly("frames", &Observations::frames)
      .def_property_readonly("dim", &Observations::dim)
      .def("__repr__", [](const Observations& o) {
        return strf("<grasphtk.Parm %s, %d frames x %d, period %lld>",
                    kind_to_string(o.kind).c_str(), o.frames(), o.dim(),
                    static_cast<long long>(o.sample_period));
      });

  m.def(
      "read_parm",
      [](const std::string& path, const pb::object& config) {
        return read_observations(path, make_config(config));
      },
      pb::arg("path"), pb::arg("config") = pb::none(),
      "Reads a parameter file (or a waveform, CSV, ... as the config says), converted to "
      "TARGETKIND as HTK's tools read it. config: None, a config file, or a dict such as "
      "{'TARGETKIND': 'USER_D_A'}.");
  m.def(
      "write_parm",
      [](const std::string& path, const FrameArray& data, const std::string& kind,
         int64_t period, bool compressed, bool crc, bool natural_order) {
        Config cfg;
        cfg.set("HPARM", "SAVECOMPRESSED", compressed ? "T" : "F");
        cfg.set("HPARM", "SAVEWITHCRC", crc ? "T" : "F");
        cfg.set("", "NATURALWRITEORDER", natural_order ? "T" : "F");
        write_observations(path, observations_from(data, kind_from_string(kind), period), cfg);
      },
      pb::arg("path"), pb::arg("data"), pb::arg("kind"), pb::arg("period"),
      pb::arg("compressed") = false, pb::arg("crc") = true, pb::arg("natural_order") = false,
      "Writes frames x dim data as HCopy does (crc: SAVEWITHCRC, HTK's default T; "
      "compressed: SAVECOMPRESSED; natural_order: NATURALWRITEORDER). kind e.g. 'USER'; "
      "period in 100 ns units.");
}

}  // namespace ghtk::py
