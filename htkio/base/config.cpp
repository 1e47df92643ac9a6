#include "htkio/base/config.h"

#include <cctype>
#include <cstdlib>

#include "htkio/base/error.h"
#include "htkio/base/files.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

const char* kind_name(ConfigKind k) {
  switch (k) {
    case ConfigKind::String: return "StrCKind";
    case ConfigKind::Int: return "IntCKind";
    case ConfigKind::Float: return "FltCKind";
    case ConfigKind::Bool: return "BoolCKind";
  }
  return "?";
}

bool num_head(const std::string& s) {
  if (s.empty()) return false;
  if (std::isdigit(static_cast<unsigned char>(s[0]))) return true;
  return (s[0] == '-' || s[0] == '+') && s.size() > 1 &&
         std::isdigit(static_cast<unsigned char>(s[1]));
}

// Types a value as HTK's ReadConfigFile does.
void type_value(ConfigEntry& e, const std::string& value) {
  e.text = value;
  if (value == "T" || value == "TRUE") {
    e.kind = ConfigKind::Bool;
    e.bool_value = true;
  } else if (value == "F" || value == "FALSE") {
    e.kind = ConfigKind::Bool;
    e.bool_value = false;
  } else if (num_head(value)) {
    char* end = nullptr;
    double x = std::strtod(value.c_str(), &end);
    if (*end == '\0') {
      if (value.find('.') == std::string::npos) {
        e.kind = ConfigKind::Int;
        e.int_value = std::strtol(value.c_str(), nullptr, 0);
      } else {
        e.kind = ConfigKind::Float;
        e.float_value = x;
      }
    } else {
      e.kind = ConfigKind::String;
    }
  } else {
    e.kind = ConfigKind::String;
  }
}

// A cursor over config text that knows its line number.
struct Cursor {
  const std::string& t;
  size_t pos = 0;
  int line = 1;
  int peek() const { return pos < t.size() ? static_cast<unsigned char>(t[pos]) : EOF; }
  int get() {
    if (pos >= t.size()) return EOF;
    char c = t[pos++];
    if (c == '\n') ++line;
    return static_cast<unsigned char>(c);
  }
  void skip_space() {
    while (peek() != EOF && std::isspace(peek())) get();
  }
  void skip_line() {
    int c;
    while ((c = get()) != EOF && c != '\n') {}
  }
};

}  // namespace

namespace {

// A config file's text, with HTK's two frames when it cannot be opened.
std::string read_config_file(const std::string& path) {
  return read_source_file(path, 5010, "ReadConfigFile: Can't open file");
}

}  // namespace

void Config::load_file(const std::string& path) { load(read_config_file(path), path, 0); }

void Config::load_text(const std::string& text, const std::string& origin) {
  load(text, origin, 0);
}

void Config::load(const std::string& text, const std::string& origin, int depth) {
  if (depth > 15)
    raise(5050, strf("ReadConfigFile: max #include depth reached (%s)", origin.c_str()));
  Cursor c{text};
  auto where = [&]() { return strf("line %d in %s", c.line, origin.c_str()); };
  while (true) {
    // Skip white space and comments; handle #include.
    c.skip_space();
    if (c.peek() == EOF) return;
    if (c.peek() == '#') {
      c.get();
      size_t eol = text.find('\n', c.pos);
      std::string rest = text.substr(c.pos, eol == std::string::npos ? std::string::npos : eol - c.pos);
      size_t p = 0;
      auto word = parse_string(rest, p);
      if (word && *word == "include") {
        auto inc = parse_string(rest, p);
        if (inc) {
          std::string path = *inc;
          if (dir_of(path).empty()) path = dir_of(origin) + path;
          std::string inc_text = read_config_file(path);
          load(inc_text, path, depth + 1);
        }
      }
      c.skip_line();
      continue;
    }
    // NAME or MODULE: NAME
    auto read_name = [&]() {
      std::string s;
      while (c.peek() != EOF && std::isalnum(c.peek()))
        s += static_cast<char>(std::toupper(c.get()));
      return s;
    };
    std::string name = read_name();
    if (name.empty()) raise(5050, "ReadConfigFile: param name expected " + where());
    std::string module;
    c.skip_space();
    if (c.peek() == ':') {
      c.get();
      module = name;
      c.skip_space();
      name = read_name();
      if (name.empty()) raise(5050, "ReadConfigFile: param name expected " + where());
      c.skip_space();
    }
    if (c.peek() != '=') raise(5050, "ReadConfigFile: = expected " + where());
    c.get();
    // Value: an HTK string on the same logical stream.
    while (c.peek() != EOF && std::isspace(c.peek())) c.get();
    if (c.peek() == EOF) raise(5050, "ReadConfig: parameter value expected " + where());
    size_t p = c.pos;
    std::optional<std::string> value;
    try {
      value = parse_string(text, p);
    } catch (HtkError& e) {
      e.wrap(5050, "ReadConfigFile: bad value " + where());
      throw;
    }
    while (c.pos < p) c.get();
    set(module, name, *value);
  }
}

void Config::set(const std::string& module, const std::string& name, const std::string& value) {
  std::string m = to_upper(module), n = to_upper(name);
  for (auto& e : entries_)
    if (e.module == m && e.name == n) {
      type_value(e, value);
      return;
    }
  ConfigEntry e;
  e.module = m;
  e.name = n;
  type_value(e, value);
  entries_.insert(entries_.begin(), e);
}

void Config::mark_seen(const std::string& module) const {
  const std::string m = to_upper(module);
  for (const ConfigEntry& e : entries_)
    if (e.module.empty() || e.module == m) *e.seen = true;
}

Config Config::channel(const std::string& channel, const std::string& as) const {
  const std::string c = to_upper(channel), a = to_upper(as);
  Config out;
  for (const ConfigEntry& e : entries_) {
    if (e.module == a) continue;
    out.entries_.push_back(e);
    if (e.module == c) out.entries_.back().module = a;
  }
  return out;
}

const ConfigEntry* Config::find(const std::string& module, const std::string& name) const {
  std::string m = to_upper(module), n = to_upper(name);
  if (!m.empty())
    for (const auto& e : entries_)
      if (e.module == m && e.name == n) {
        *e.seen = true;
        return &e;
      }
  for (const auto& e : entries_)
    if (e.module.empty() && e.name == n) {
      *e.seen = true;
      return &e;
    }
  return nullptr;
}

static const ConfigEntry* typed(const Config& c, const std::string& module,
                                const std::string& name, ConfigKind want) {
  const ConfigEntry* e = c.find(module, name);
  if (e && e->kind != want && !(e->kind == ConfigKind::Int && want == ConfigKind::Float))
    raise(5072, strf("FindConfParm: %s is %s but should be type %s", e->name.c_str(),
                     kind_name(e->kind), kind_name(want)));
  return e;
}

std::optional<std::string> Config::get_string(const std::string& module,
                                              const std::string& name) const {
  const ConfigEntry* e = typed(*this, module, name, ConfigKind::String);
  if (!e) return std::nullopt;
  return e->text;
}

std::optional<bool> Config::get_bool(const std::string& module, const std::string& name) const {
  const ConfigEntry* e = typed(*this, module, name, ConfigKind::Bool);
  if (!e) return std::nullopt;
  return e->bool_value;
}

std::optional<long> Config::get_int(const std::string& module, const std::string& name) const {
  const ConfigEntry* e = typed(*this, module, name, ConfigKind::Int);
  if (!e) return std::nullopt;
  return e->int_value;
}

std::optional<double> Config::get_float(const std::string& module, const std::string& name) const {
  const ConfigEntry* e = typed(*this, module, name, ConfigKind::Float);
  if (!e) return std::nullopt;
  return e->kind == ConfigKind::Int ? static_cast<double>(e->int_value) : e->float_value;
}

std::string Config::string_or(const std::string& m, const std::string& n,
                              const std::string& d) const {
  return get_string(m, n).value_or(d);
}
bool Config::bool_or(const std::string& m, const std::string& n, bool d) const {
  return get_bool(m, n).value_or(d);
}
long Config::int_or(const std::string& m, const std::string& n, long d) const {
  return get_int(m, n).value_or(d);
}
double Config::float_or(const std::string& m, const std::string& n, double d) const {
  return get_float(m, n).value_or(d);
}

std::string Config::print() const {
  std::string out = "\n";
  if (entries_.empty()) {
    out += "No HTK Configuration Parameters Set\n";
  } else {
    out += strf("HTK Configuration Parameters[%d]\n", static_cast<int>(entries_.size()));
    out += strf("  %-14s  %-14s  %16s\n", "Module/Tool", "Parameter", "Value");
    for (const auto& e : entries_) {
      out += strf("%c %-14s  %-14s  ", *e.seen ? ' ' : '#', e.module.c_str(), e.name.c_str());
      switch (e.kind) {
        case ConfigKind::String: out += strf("%16s", e.text.c_str()); break;
        case ConfigKind::Bool: out += strf("%16s", e.bool_value ? "TRUE" : "FALSE"); break;
        case ConfigKind::Int: out += strf("%16ld", e.int_value); break;
        case ConfigKind::Float: out += strf("%16f", e.float_value); break;
      }
      out += "\n";
    }
  }
  out += "\n";
  return out;
}

}  // namespace ghtk
