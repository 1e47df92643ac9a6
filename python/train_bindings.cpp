// Forward-backward over one utterance with HERest's engine: the total log
// likelihood and each state's occupation (the sum over frames of its
// posterior, as HERest accumulates it and writes it with -s).
#include <memory>
#include <string>

#include "hmmdefs/train/embedded_trainer.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"
#include "python/bindings.h"

namespace ghtk::py {

namespace {

struct Alignment {
  double log_likelihood = 0.0;
  int frames = 0;
  pb::dict occupation;  // physical model name -> occupation of states 2..N-1
};

// The model names of labels given as names or (start, end, name[, score]).
Transcription names_of(const pb::iterable& labels) {
  LabelList list;
  for (const pb::handle& item : labels) {
    Label l;
    l.name = pb::isinstance<pb::str>(item) ? item.cast<std::string>()
                                           : item.cast<pb::tuple>()[2].cast<std::string>();
    list.labels.push_back(std::move(l));
  }
  Transcription t;
  t.alternatives.push_back(std::move(list));
  return t;
}

// HERest's trainer for a set, and one workspace: the set is read, never
// updated.
class ForwardBackward {
 public:
  ForwardBackward(HmmSet& hs, const EmbeddedTrainerOptions& opt)
      : kind_(hs.opts.parm_kind), rep_("grasphtk", &log_, 0), trainer_(hs, opt, rep_), ws_(trainer_.make_workspace()) {}

  // HtkError 7321 for a label without a model, 7350 for data of another
  // kind or size than the set's, 7324 when no path survives the beams.
  Alignment run(const Observations& obs, const pb::iterable& labels) {
    const std::vector<int> models = trainer_.model_sequence(names_of(labels));
    log_.clear();
    if (!trainer_.accumulate(*ws_, models, obs, "data", rep_))
      raise(7324, "forward_backward: bad data or over pruning");
    Alignment a;
    a.log_likelihood = ws_->utt.log_prob;
    a.frames = obs.frames();
    const fb::FlatSet& set = trainer_.flat();
    for (const fb::FlatModel& fm : set.models) {
      pb::array_t<double> occ(static_cast<pb::ssize_t>(fm.states.size()));
      // Every stream's block holds the state's occupation: the first one's.
      for (size_t j = 0; j < fm.states.size(); ++j)
        occ.mutable_data()[j] = ws_->utt.block(set.stream(fm.states[j], 0).acc)[0];
      a.occupation[pb::str(fm.name)] = occ;
    }
    return a;
  }
  ParmKind kind() const { return kind_; }

 private:
  ParmKind kind_;     // the set's, for frames given as a bare array
  std::string log_;  // the engine's warnings and trace, not shown
  Reporter rep_;
  EmbeddedTrainer trainer_;
  std::unique_ptr<EmbeddedTrainer::Workspace> ws_;
};

}  // namespace

void bind_forward_backward(pb::module_& m) {
  pb::class_<Alignment>(m, "Alignment", "What forward-backward found for one utterance.")
      .def_readonly("log_likelihood", &Alignment::log_likelihood, "total log likelihood")
      .def_readonly("frames", &Alignment::frames)
      .def_readonly("occupation", &Alignment::occupation,
                    "{physical model: occupation of each emitting state}");
  pb::class_<ForwardBackward>(m, "ForwardBackward",
                              "HERest's forward-backward engine for a model set.")
      .def(pb::init([](HmmSet& hs, const pb::object& pruning, const pb::object& config) {
             EmbeddedTrainerOptions opt = EmbeddedTrainerOptions::from_config(make_config(config));
             if (!pruning.is_none()) {
               const auto t = pruning.cast<std::vector<double>>();
               if (t.size() != 1 && t.size() != 3)
                 throw pb::value_error("pruning is (beam,) or (beam, increment, limit)");
               opt.prune.init = t[0];
               opt.prune.inc = t.size() == 3 ? t[1] : 0.0;
               opt.prune.limit = t.size() == 3 ? t[2] : t[0];
             }
             return new ForwardBackward(hs, opt);
           }),
           pb::arg("hmmset"), pb::arg("pruning") = pb::none(), pb::arg("config") = pb::none(),
           pb::keep_alive<1, 2>(), "pruning: HERest's -t beam [inc limit]")
      .def("run", &ForwardBackward::run, pb::arg("parm"), pb::arg("labels"),
           "Aligns a Parm with labels (model names, or label tuples)")
      .def(
          "run",
          [](ForwardBackward& f, const FrameArray& data, const pb::iterable& labels) {
            return f.run(observations_from(data, f.kind(), 0), labels);
          },
          pb::arg("data"), pb::arg("labels"), "The same for frames x dim data");
}

}  // namespace ghtk::py
