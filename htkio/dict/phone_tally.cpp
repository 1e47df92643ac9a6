#include "htkio/dict/phone_tally.h"

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

constexpr size_t kMaxPhoneVocab = 500;

// HTK's TriStrip: the part after the first '-', up to the last '+'.
std::string base_phone(const std::string& s) {
  size_t dash = s.find('-');
  std::string b = dash == std::string::npos ? s : s.substr(dash + 1);
  size_t plus = b.rfind('+');
  return plus == std::string::npos ? b : b.substr(0, plus);
}

}  // namespace

void PhoneTally::define(const std::string& phone) {
  if (defined_.size() == kMaxPhoneVocab) raise(1430, "LoadPhoneList: MAXPVOC exceeded");
  defined_.push_back(phone);
  aux_[phone] = -1;
}

// The flag: 0 new, -1 predefined, -2/-3 the same once listed, > 0 counts.
void PhoneTally::put(const std::string& phone) {
  int& a = aux_[phone];
  if ((a == 0 || a == -1) && list_) {
    list_text_ += rewrite_string(phone, '\\') + "\n";
    a -= 2;
  }
  int& b = aux_[base_phone(phone)];
  if (b <= 0) {
    if (b == 0 || b == -2) {
      if (fresh_.size() == kMaxPhoneVocab) raise(1430, "PutPhone: MAXPVOC exceeded");
      fresh_.push_back(base_phone(phone));
    }
    b = 0;
  }
  ++b;
}

int PhoneTally::count(const std::string& name) const {
  auto it = aux_.find(name);
  return it == aux_.end() || it->second < 0 ? 0 : it->second;
}

std::string PhoneTally::usage_counts() const {
  std::string out;
  auto section = [&](const char* title, const std::vector<std::string>& names) {
    if (names.empty()) return;
    out += std::string(title) + "\n---------------------\n";
    for (size_t i = 0; i < names.size(); ++i)
      out += strf(" %2d. %-5s : %5d\n", static_cast<int>(i) + 1, names[i].c_str(), count(names[i]));
  };
  section("Def Phone Usage Counts", defined_);
  section("New Phone Usage Counts", fresh_);
  return out;
}

}  // namespace ghtk
