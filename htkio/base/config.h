// HTK configuration files: "[MODULE:] NAME = value" lines, '#' comments,
// "#include file", names upper-cased, values typed as HTK types them
// (T/TRUE/F/FALSE booleans, integers, floats with a '.', else strings).
// A module-qualified entry beats an unqualified one for that module.
#pragma once
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ghtk {

enum class ConfigKind { String, Int, Float, Bool };

struct ConfigEntry {
  std::string module;  // "" for a global entry; upper case
  std::string name;    // upper case
  ConfigKind kind = ConfigKind::String;
  std::string text;    // the value as written (strings: unquoted)
  long int_value = 0;
  double float_value = 0.0;
  bool bool_value = false;
  // Set once a module has looked the entry up: -D's listing at exit marks
  // unused entries with '#', as HTK does. Shared by copies of the Config,
  // since tools hand modules adjusted copies.
  std::shared_ptr<std::atomic<bool>> seen = std::make_shared<std::atomic<bool>>(false);
};

class Config {
 public:
  // Reads a config file (and its #includes). Throws HtkError 5010/5050,
  // naming the file and line.
  void load_file(const std::string& path);
  // Parses config text; origin names it in error messages.
  void load_text(const std::string& text, const std::string& origin);
  // Sets one entry from a value string, typed as a file value would be.
  void set(const std::string& module, const std::string& name, const std::string& value);

  // The entry seen by `module`: a MODULE:NAME entry first, then a global
  // NAME. module may be "" (global only).
  const ConfigEntry* find(const std::string& module, const std::string& name) const;
  // Typed getters; nullopt if unset. A value of the wrong type is
  // HTK's error 5072. get_float also accepts integers.
  std::optional<std::string> get_string(const std::string& module, const std::string& name) const;
  std::optional<bool> get_bool(const std::string& module, const std::string& name) const;
  std::optional<long> get_int(const std::string& module, const std::string& name) const;
  std::optional<double> get_float(const std::string& module, const std::string& name) const;

  // Convenience: value or default.
  std::string string_or(const std::string& module, const std::string& name,
                        const std::string& dflt) const;
  bool bool_or(const std::string& module, const std::string& name, bool dflt) const;
  long int_or(const std::string& module, const std::string& name, long dflt) const;
  double float_or(const std::string& module, const std::string& name, double dflt) const;

  // HTK's GetConfig(module): every entry of `module` and every global one
  // counts as seen (for -D), as when an HTK module initialises itself.
  void mark_seen(const std::string& module) const;

  // HTK's SetChannel: the configuration as module `as` sees it when it
  // reads channel `channel`'s entries (HERest -r reads its two data files
  // through channels HPARM1 and HPARM2): `channel:` entries become `as:`
  // ones, and the `as:` entries are no longer seen.
  Config channel(const std::string& channel, const std::string& as) const;

  // The -D listing, laid out as HTK prints it (newest entry first).
  std::string print() const;
  bool empty() const { return entries_.empty(); }
  // Entries in HTK's list order (newest first).
  const std::vector<ConfigEntry>& entries() const { return entries_; }

 private:
  void load(const std::string& text, const std::string& origin, int depth);
  std::vector<ConfigEntry> entries_;  // newest first, as HTK's list
};

}  // namespace ghtk
