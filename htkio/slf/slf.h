// HTK Standard Lattice Format (SLF): word networks and lattices.
//
// A file holds zero or more sub-lattices (each with a SUBLAT= header and
// ended by a "." line) followed by the main lattice. Reading follows
// HTK 3.4.1's reader: header fields by full name except N and L, node and
// link fields by their first letter (so "WORD=" is W, "time=" is t), any
// field order, '#' comments, HTK quoting. Scores are held as natural logs
// (converted from "base" on input and back on output, as HTK does).
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace ghtk {

struct SlfNode {
  std::string word = "!NULL";            // W=, "!NULL" for null nodes
  int variant = -1;                      // v= (HTK counts from 1); -1 = not given
  double time = -1;                      // t= in seconds; < 0 = not given
  std::optional<std::string> sublat;     // L= name of a sub-lattice
  std::optional<std::string> tag;        // s= semantic tag
  // No word at all (a decoder lattice's start and end): written as !NULL
  // without v= or s=, as HTK writes its NULL word.
  bool no_word = false;
  bool is_null() const { return !sublat && word == "!NULL"; }
};

struct SlfLink {
  int start = 0, end = 0;  // S= E= node indices
  double lm = 0;           // l= (natural log)
  double acoustic = 0;     // a= (natural log)
  double pron = 0;         // r= (natural log)
  std::string align;       // d= as written (":model,dur,like:...")
};

struct Lattice {
  std::string version = "1.0";
  std::string utterance;    // UTTERANCE= ("" = none)
  std::string sublat_name;  // SUBLAT= of a sub-lattice ("" for the main one)
  std::string lmname, vocab, hmms;
  double lmscale = 1, wdpenalty = 0, acscale = 1, prscale = 1;
  double base = 1;          // log base of the scores in the file; 0 = linear
  double tscale = 1;
  // Which optional fields the file had (HTK's lat->format bits).
  bool has_times = false, has_variants = false, has_tags = false;
  bool has_lm = false, has_acoustic = false, has_pron = false, has_align = false;
  std::vector<SlfNode> nodes;
  std::vector<SlfLink> links;
  // Sub-lattices of a main lattice, in the order they are defined in the
  // file (a sub-lattice referring to another one refers to an earlier one).
  std::vector<Lattice> sublattices;

  // The single node without predecessors / successors (HTK insists on one).
  int start_node() const;
  int end_node() const;
  const Lattice* find_sublattice(const std::string& name) const;
};

// Which fields format_slf writes (HTK's LatFormat bits). The default is
// what HParse writes: words on nodes, no scores.
struct SlfWriteOptions {
  bool times = false, variants = false, tags = false;
  bool lm = false, acoustic = false, pron = false, align = false;
  bool words_on_links = false;  // W= (and v=) on links, nodes only with times (HTK ALABS)
  bool sort = true;  // HTK sorts nodes by time and links by end then start
  bool binary = false;  // numeric fields as NAME~ and 4 big-endian bytes (HParse -b)
};

// A word as HTK writes it in lattices and dictionaries (ReWriteString with
// the escape character): backslashes and a leading quote are escaped,
// unprintable bytes written as \ooo.
std::string slf_escape(const std::string& s);

Lattice read_slf(const std::string& path);  // HtkError with file and line on bad input
Lattice parse_slf(const std::string& text, const std::string& origin);
std::string format_slf(const Lattice& lat, const SlfWriteOptions& opt = {});
// A file that cannot be created raises code (HParse's 3111, HBuild's 3011).
void write_slf(const std::string& path, const Lattice& lat, const SlfWriteOptions& opt = {},
               int code = 3111);

}  // namespace ghtk
