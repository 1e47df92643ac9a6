// The network HParse builds while parsing, and the graph operations HTK
// applies to it (sub-network substitution, glue-node removal, the
// context-dependent loop of << >>, conversion to a lattice).
//
// Nodes have successor and predecessor "link sets" that several nodes may
// share (alternatives share them); which sets are shared decides where the
// SLF gets !NULL nodes, so the sharing, capacity growth and the order of
// every pass follow HTK 3.4.1 exactly to give the same SLF bytes.
#pragma once
#include <deque>
#include <string>
#include <unordered_map>
#include <vector>

#include "htkio/base/report.h"
#include "lattice/wordnet/grammar.h"

namespace ghtk::hparse {

constexpr int kChunk = 3;     // HTK's smallest link-set allocation
constexpr int kNoName = 0;    // name id of glue nodes (HTK: NULL)

struct Node;
struct NodeInfo;

struct LinkSet {
  int nuse = 1;      // nodes sharing the set; negated as a "seen" mark
  int max = kChunk;  // capacity as HTK allocates it
  std::vector<Node*> links;
  NodeInfo* info = nullptr;  // the !NULL node a shared set becomes
};

enum class NodeType { Unknown, WdInternal, WdExternal, WdBegin, WdEnd, Null };

struct NodeInfo {
  NodeType type = NodeType::Unknown;
  bool seen = false;
  Node* history = nullptr;
  int num = 0;
};

struct Node {
  int name = kNoName;  // model/word name id; kNoName for glue
  int ext = kNoName;   // external name (or Builder::kSubNet for variables)
  LinkSet* succ = nullptr;
  LinkSet* pred = nullptr;
  Node* chain = nullptr;  // every node of a network on one list
  Node* clone = nullptr;  // scratch: copy made by clone()
  struct Net* subnet = nullptr;  // scratch: sub-network of a << >> element
  NodeInfo* info = nullptr;
};

struct Net {
  Node* entry = nullptr;
  Node* exit = nullptr;
  Node* chain = nullptr;
};

class Builder {
 public:
  Builder();

  // Name ids: interned strings; variables and models share the space.
  int intern(const std::string& s);
  const std::string& name(int id) const { return names_[id]; }
  int kEnter, kExit, kEnterExit, kSubNet, kWdBegin, kWdEnd, kTloopBegin, kTloopEnd, kEmpty;

  Node* chain = nullptr;  // the network being built
  Node* create(int name, Node** on, int max_succ, int max_pred);
  Node* glue() { return create(kNoName, &chain, kChunk, kChunk); }
  void join(Node* a, Node* b);
  void head_merge(Node* a, Node* b);
  void tail_merge(Node* a, Node* b);

  void define(int name, Net net);
  bool defined(int name) const { return defs_.count(name) != 0; }
  void expand_subnets(Node** chain);
  void make_triloop(Node*& hd, Node*& tl);

  void remove_discon(Net& net);
  void remove_glue(Net& net);
  CompiledGrammar to_lattice(Net& net, bool compat, Reporter* rep);

 private:
  // make_triloop's steps, at HTK's seams (grammar_triloop.cpp).
  struct TriName {
    int l = -1, m = -1, r = -1;  // ids of L-X+R; -1: no context given
  };
  struct TriLoop;
  Node* skip_loop_glue(Node* p, bool begin);
  TriName split_tri_name(std::string s);
  void add_tloop_ends(TriLoop& loop);
  void substitute_variables(TriLoop& loop);
  bool context_matches(int s, int ctx) const;
  void fill_join_matrix(TriLoop& loop, bool succ);
  void make_loop_links(TriLoop& loop, bool succ);

  LinkSet* new_set(int size);
  void free_set(LinkSet* ls);
  void resize(LinkSet* ls, int size);
  void free_node(Node* p);
  static bool linked(const LinkSet* ls, const Node* x);
  void append(LinkSet* ls, Node* x);
  Net clone(const Net& proto);
  void substitute(Net& sub, Node* p);
  static void delete_link(Node* x, LinkSet* ls);
  LinkSet* merge_links(LinkSet* from, LinkSet* to);
  static bool can_compact(const Node* p);
  void compact(Node* p);
  NodeInfo* new_info(NodeType t);

  std::vector<std::string> names_;
  std::unordered_map<std::string, int> ids_;
  std::unordered_map<int, Net*> defs_;
  std::deque<Node> nodes_;
  std::deque<LinkSet> sets_;
  std::deque<Net> nets_;
  std::deque<NodeInfo> infos_;
};

}  // namespace ghtk::hparse
