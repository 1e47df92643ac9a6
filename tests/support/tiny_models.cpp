#include "tests/support/tiny_models.h"

#include <cmath>

#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/strings.h"
#include "htkio/parm/parmkind.h"

namespace ghtk::test {

std::string lr_model_text(const std::string& name, const std::vector<float>& means, float var,
                          float self_loop) {
  const int n = static_cast<int>(means.size()) + 2;
  std::string t = strf("~h \"%s\"\n<BEGINHMM>\n<NUMSTATES> %d\n", name.c_str(), n);
  for (int j = 0; j + 2 < n; ++j)
    t += strf("<STATE> %d\n<MEAN> 1\n %e\n<VARIANCE> 1\n %e\n", j + 2, means[j], var);
  t += strf("<TRANSP> %d\n", n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double a = 0.0;
      if (i == 0) a = j == 1 ? 1.0 : 0.0;
      else if (i < n - 1 && j == i) a = self_loop;
      else if (i < n - 1 && j == i + 1) a = 1.0 - self_loop;
      t += strf(" %e", a);
    }
    t += "\n";
  }
  return t + "<ENDHMM>\n";
}

std::unique_ptr<TinySet> tiny_set(const std::vector<std::string>& model_texts,
                                  const std::vector<std::string>& names) {
  auto s = std::make_unique<TinySet>();
  std::string mmf = "~o\n<STREAMINFO> 1 1\n<VECSIZE> 1<NULLD><USER>\n";
  for (const std::string& m : model_texts) mmf += m;
  std::string list;
  for (const std::string& n : names) list += n + "\n";
  spit(s->dir / "hmmdefs", mmf);
  spit(s->dir / "list", list);
  s->hs = load_hmm_set({s->dir / "hmmdefs"}, s->dir / "list", MmfConfig{});
  return s;
}

Observations user_frames(const std::vector<std::vector<float>>& rows) {
  Observations o;
  o.kind = USER;
  o.sample_period = 100000;
  o.data.resize(static_cast<int>(rows.size()), rows.empty() ? 0 : static_cast<int>(rows[0].size()));
  for (size_t t = 0; t < rows.size(); ++t)
    for (size_t k = 0; k < rows[t].size(); ++k) o.data(t, k) = rows[t][k];
  return o;
}

Observations user_frames_1d(const std::vector<float>& x) {
  std::vector<std::vector<float>> rows;
  for (float v : x) rows.push_back({v});
  return user_frames(rows);
}

double log_gauss(double x, double mean, double var) {
  return -0.5 * (std::log(2.0 * M_PI * var) + (x - mean) * (x - mean) / var);
}

}  // namespace ghtk::test
