// The builder: Definition + Registry -> Program. It resolves every name, binds ports to
// blackboard slots, compiles scripts, and reports every problem it finds with its location.
#include "load/builder_impl.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <optional>
#include <set>

namespace libero {

using namespace std::string_view_literals;  // tag == "SubTree"sv compares sizes first, no strlen

namespace {

// The last `n` < 8 bytes at `p` as one word, in loads of four, two and one (a memcpy of a
// variable size is a call; a byte at a time was a fifth of hashing).
std::uint64_t loadTail(const char* p, std::size_t n) {
  std::uint64_t word = 0;
  if (n & 4) {
    std::uint32_t four;
    std::memcpy(&four, p, 4);
    word = four, p += 4;
  }
  if (n & 2) {
    std::uint16_t two;
    std::memcpy(&two, p, 2);
    word = word << 16 | two, p += 2;
  }
  if (n & 1) word = word << 8 | static_cast<unsigned char>(*p);
  return word;
}

// Mixes `x` into the fingerprint `h`: a multiply and a rotation, so that order matters.
std::uint64_t mix(std::uint64_t h, std::uint64_t x) {
  h = (h ^ x) * 0x9e3779b97f4a7c15ull;
  return h ^ (h >> 29);
}

// Mixes a text, eight bytes a step (a byte a step was 8% of a build), then its length, so that
// "ab" + "c" and "a" + "bc" differ.
std::uint64_t mix(std::uint64_t h, std::string_view s) {
  std::size_t i = 0;
  for (; i + 8 <= s.size(); i += 8) {
    std::uint64_t word;
    std::memcpy(&word, s.data() + i, 8);
    h = mix(h, word);
  }
  if (i < s.size()) h = mix(h, loadTail(s.data() + i, s.size() - i));
  return mix(h, s.size());
}

}  // namespace

bool isHookAttribute(std::string_view name) {
  if (name.empty() || name[0] != '_') return false;  // the common case, without a set lookup
  static const std::set<std::string_view> names = {"_failureIf", "_successIf", "_skipIf",
                                                   "_while",     "_onSuccess", "_onFailure",
                                                   "_onHalted",  "_post"};
  return names.count(name) > 0;
}

bool isReservedAttribute(std::string_view name) {
  if (name.empty() || (name[0] != 'n' && name[0] != 'I' && name[0] != '_')) return false;
  return name == "name"sv || name == "ID"sv || name == "_autoremap"sv || isHookAttribute(name);
}

// ---------------------------------------------------------------------------------------------

Builder::Builder(const Registry& registry, BlackboardSchema& schema, ParamTable& params,
                 Diagnostics& diag)
    : registry_(registry),
      schema_(schema),
      params_(params),
      diag_(diag),
      data_(std::make_unique<ProgramData>()) {
  data_->params = &params_;
  scopes_.push_back({"", {}, false, {}, kNoCall});
}

void Builder::fillInfo(NodeSpec& spec, const NodeDef& def, const std::string& id,
                       std::string_view path) {
  // The whole path, for the build only: placePaths makes it a segment below the parent's.
  char* text = static_cast<char*>(paths_.allocate(path.size(), 1));
  std::copy(path.begin(), path.end(), text);
  spec.info.segmentText = new (paths_.allocate(sizeof(std::string_view), alignof(std::string_view)))
      std::string_view(text, path.size());
  const AttributeDef* name = def.attribute("name");
  spec.info.nameText = keep(name ? std::string_view(name->value) : std::string_view(id));
  spec.info.idText = spec.info.name() == id ? spec.info.nameText : keep(id);
  spec.info.where = def.where;
  std::uint64_t h = mix(1469598103934665603ull, def.tag);
  // Attributes in name order, so that reordering them does not change the fingerprint. Most
  // elements have a handful: sorted on the stack, without an allocation.
  auto before = [](const AttributeDef* a, const AttributeDef* b) {
    return a->name != b->name ? a->name < b->name : a->value < b->value;
  };
  constexpr std::size_t kInline = 16;
  const std::size_t n = def.attributes.size();
  const AttributeDef* inlineAttrs[kInline];
  std::vector<const AttributeDef*> heapAttrs;
  const AttributeDef** attrs = inlineAttrs;
  if (n > kInline) {
    heapAttrs.resize(n);
    attrs = heapAttrs.data();
  }
  for (std::size_t i = 0; i < n; ++i) attrs[i] = &def.attributes[i];
  std::sort(attrs, attrs + n, before);
  for (std::size_t i = 0; i < n; ++i) h = mix(mix(h, attrs[i]->name), attrs[i]->value);
  for (const auto& c : def.children) {
    const AttributeDef* childName = c.attribute("name");
    h = mix(mix(h, c.tag), childName ? std::string_view(childName->value) : std::string_view());
  }
  spec.info.fingerprint = h;
}

// Made on the first script: a Lua state costs as much as reading 500 nodes, and most trees of a
// big program have no script.
ScriptCompiler& Builder::scripts() {
  if (!data_->scripts) data_->scripts = makeLuaScriptCompiler();
  return *data_->scripts;
}

void* Builder::specMemory(std::size_t size, std::size_t align) {
  return data_->arena.allocate(size, align);
}

void Builder::adopt(NodeSpec* spec) { data_->specs.push_back(spec); }

const std::string_view* Builder::keep(std::string_view text) {
  if (text == *lastKept_) return lastKept_;  // siblings often share their kind
  const std::string_view*& cached = kept_[std::hash<std::string_view>{}(text) % kept_.size()];
  if (!cached || *cached != text) {
    char* copy = static_cast<char*>(data_->arena.allocate(text.size(), 1));
    std::copy(text.begin(), text.end(), copy);
    cached = new (data_->arena.allocate(sizeof(std::string_view), alignof(std::string_view)))
        std::string_view(copy, text.size());
  }
  return lastKept_ = cached;
}

void Builder::placePaths() {
  std::vector<NodeSpec*>& specs = data_->specs;
  for (NodeSpec* s : specs)
    for (const NodeSpec* c : s->children())
      if (!c->info.parent) const_cast<NodeSpec*>(c)->info.parent = &s->info;
  // Every segment still holds its whole path here: the parent's is the prefix to take off.
  struct Placed {
    std::string_view segment;
    std::uint32_t ordinal = 0;
    bool below = false;  // the path extends the parent's (the compilers' paths always do)
  };
  std::vector<Placed> placed(specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const NodeInfo& n = specs[i]->info;
    Placed& p = placed[i];
    p.segment = n.segment();
    if (n.parent) {
      const std::string_view above = n.parent->segment();
      p.below = p.segment.size() > above.size() + 1 && p.segment.starts_with(above) &&
                p.segment[above.size()] == '/';
      if (p.below) p.segment.remove_prefix(above.size() + 1);
    }
    const std::size_t hash = p.segment.rfind('#');
    if (hash != std::string_view::npos && hash + 1 < p.segment.size() &&
        p.segment[hash + 1] != '0' && p.segment.substr(0, hash) == n.name()) {
      const std::string_view digits = p.segment.substr(hash + 1);
      const char* end = digits.data() + digits.size();
      const auto [stop, ec] = std::from_chars(digits.data(), end, p.ordinal);
      if (ec == std::errc() && stop == end)
        p.segment = n.name();
      else
        p.ordinal = 0;
    }
  }
  for (std::size_t i = 0; i < specs.size(); ++i) {
    NodeInfo& n = specs[i]->info;
    if (!placed[i].below) n.parent = nullptr;
    n.segmentText = placed[i].segment == n.name() ? n.nameText : keep(placed[i].segment);
    n.ordinal = placed[i].ordinal;
  }
}

const NodeDef* Builder::definition(const std::string& id) const {
  auto it = definitions_.find(id);
  return it == definitions_.end() ? nullptr : it->second;
}

// ---- documents ------------------------------------------------------------------------------

void Builder::addDocuments(const std::vector<Document>& docs) {
  std::size_t references = 0;
  for (const auto& doc : docs)
    references += doc.references;  // a 10,000-node tree adds 18,000 slots
  schema_.reserve(references);
  firstUse_.reserve(schema_.size() + references);
  referenced_.reserve(schema_.size() + references);
  for (const auto& doc : docs) {
    data_->files.push_back(doc.path);
    for (const auto& def : doc.definitions) {
      if (def.tag == "TreeNodesModel") {
        for (const auto& m : def.children)
          if (m.tag == "SubTree") models_[m.attributeOr("ID")] = &m;
        continue;
      }
      const AttributeDef* id = def.attribute("ID");
      if (!id || id->value.empty()) {
        diag_.error(def.where, "<" + def.tag + "> needs an ID attribute");
        continue;
      }
      if (!findDefinitionCompiler(def.tag)) {
        auto tags = definitionTags();
        diag_.error(def.where, "unknown definition <" + def.tag + ">", didYouMean(def.tag, tags));
        continue;
      }
      if (registry_.find(id->value)) {
        diag_.error(id->where,
                    "definition ID '" + id->value + "' is already the name of a registered node");
        continue;
      }
      auto [it, inserted] = definitions_.emplace(id->value, &def);
      if (!inserted) {
        diag_.error(id->where, "duplicate definition ID '" + id->value + "'",
                    "first defined at " + it->second->where.str());
      }
    }
  }
}

// The main behaviour: `mainName`, else the first main_tree_to_execute in reading order, else the
// only definition. Several definitions without a main are an error, unless `library` allows them
// (`main` is left empty then). False after an error.
bool Builder::chooseMain(const std::vector<Document>& docs, const std::string& mainName,
                         bool library, std::string& main, const SourceLocation& mainWhere) {
  main = mainName;
  // Where the main behaviour was named, for the error when it does not exist.
  SourceLocation where =
      mainWhere.line > 0 ? mainWhere
                         : SourceLocation{docs.empty() ? std::string() : docs.front().path, 1, 1};
  if (main.empty()) {
    for (const auto& d : docs)
      if (!d.mainTree.empty()) {
        main = d.mainTree;
        where = d.mainTreeWhere;
        break;
      }
  }
  if (main.empty()) {
    if (definitions_.size() == 1) {
      main = definitions_.begin()->first;
    } else if (library && definitions_.size() > 1) {
      return true;
    } else if (!docs.empty()) {
      diag_.error({docs.front().path, 1, 1},
                  definitions_.empty()
                      ? "no behaviour is defined"
                      : "several definitions and no main_tree_to_execute: say which one runs");
      return false;
    }
  }
  if (!definition(main)) {
    diag_.error(where, "main behaviour '" + main + "' is not defined",
                didYouMean(main, definitionIds()));
    return false;
  }
  return true;
}

std::vector<std::string> Builder::definitionIds() const {
  std::vector<std::string> ids;
  for (const auto& [id, d] : definitions_) ids.push_back(id);
  return ids;
}

// ---- nodes ----------------------------------------------------------------------------------

// A tree names a few kinds thousands of times: each is looked up in the node compilers and the
// registry (both ordered maps) once per build.
const Builder::KindLookup& Builder::lookUp(const std::string& id) {
  // Siblings are often of one kind (a sequence of conditions, the leaves of a generated tree):
  // the last answer is checked before the table.
  if (lastKind_ && lastKind_->first == id) return lastKind_->second;
  auto [it, inserted] = kinds_.try_emplace(id);
  lastKind_ = &*it;
  if (inserted) {
    it->second.compiler = findNodeCompiler(id);
    if (!it->second.compiler) it->second.kind = registry_.find(id);
  }
  return it->second;
}

const NodeSpec* Builder::compileNode(const NodeDef& def, std::string_view path) {
  if (def.tag == "SubTree"sv) {
    const AttributeDef* id = def.attribute("ID");
    if (!id) {
      diag_.error(def.where, "<SubTree> needs an ID attribute naming the tree to run");
      return nullptr;
    }
    if (!def.children.empty())
      diag_.error(def.children.front().where, "<SubTree> takes no children");
    const NodeSpec* spec = compileReference(id->value, def, path);
    // Its own pre/post-conditions run in the caller's scope (BT.CPP §5).
    if (spec) hooks(def, *const_cast<NodeSpec*>(spec));
    return spec;
  }
  const std::string* idText = &def.tag;  // the element's own strings: not copied
  const bool explicitForm = def.tag == "Action"sv || def.tag == "Condition"sv ||
                            def.tag == "Control"sv || def.tag == "Decorator"sv;
  if (explicitForm) {
    const AttributeDef* a = def.attribute("ID");
    // <Condition if="..."/>: the script condition, not the explicit form of a registered node.
    if (!a && findNodeCompiler(def.tag))
      return (*findNodeCompiler(def.tag))(def, def.tag, path, *this);
    if (!a) {
      diag_.error(def.where, "<" + def.tag + "> needs an ID attribute naming the node");
      checkBelowUnknown(def, path);
      return nullptr;
    }
    idText = &a->value;
  } else if (const AttributeDef* a = def.attribute("ID")) {
    diag_.error(a->where, "<" + def.tag +
                              "> is already a node ID; an ID attribute is only allowed on "
                              "<Action>, <Condition>, <Control>, <Decorator> and <SubTree>");
  }
  const std::string& id = *idText;
  const KindLookup& found = lookUp(id);
  if (found.compiler) return (*found.compiler)(def, id, path, *this);
  const NodeKind* kind = found.kind;
  if (!kind) {
    reportUnknownKind(def, id);
    checkBelowUnknown(def, path);
    return nullptr;
  }
  const NodeManifest& m = kind->manifest;
  const int n = static_cast<int>(def.children.size());
  if (n < m.minChildren || (m.maxChildren >= 0 && n > m.maxChildren)) {
    std::string expected = m.maxChildren == 0   ? "no children"
                           : m.maxChildren == 1 ? "exactly 1 child"
                           : m.maxChildren < 0  ? "at least " + std::to_string(m.minChildren) +
                                                     " child" + (m.minChildren == 1 ? "" : "ren")
                                               : std::to_string(m.minChildren) + " to " +
                                                     std::to_string(m.maxChildren) + " children";
    diag_.error(def.where, std::string(toString(m.category)) + " '" + id + "' takes " + expected +
                               ", found " + std::to_string(n));
  }
  auto* spec = makeSpec<KindSpec>(def, id, path);
  spec->kind = kind;
  spec->setPorts(bindPorts(m, def, {}));
  // What a node's ports are bound to is part of what it is: the same element under a SubTree
  // whose remapping changed reads other entries, and must not keep its old bindings over a
  // reload (slot ids of a key never change, so an unchanged binding keeps the fingerprint).
  for (const PortBinding& b : spec->ports())
    spec->info.fingerprint = mix(spec->info.fingerprint, std::uint64_t{b.slot()});
  if (kind->check) kind->check(def, spec->ports(), diag_);
  for (const auto& p : m.params) {
    if (params_.declare(p) == kNoParam)
      diag_.error(def.where,
                  id + " declares parameter '" + p.name + "' as " + describeDeclaration(p) +
                      ", but it is already declared as " +
                      describeDeclaration(params_.spec(params_.find(p.name))),
                  "declarations of one parameter must agree in type, default, range and unit");
  }
  hooks(def, *spec);
  const ChildPaths paths(path, def.children);
  std::vector<const NodeSpec*> children;
  children.reserve(def.children.size());
  for (std::size_t i = 0; i < def.children.size(); ++i) {
    if (const NodeSpec* c = compileNode(def.children[i], paths[i])) children.push_back(c);
  }
  spec->setChildren(children, data_->arena);
  return spec;
}

void Builder::reportUnknownKind(const NodeDef& def, const std::string& id) {
  if (definition(id)) {
    diag_.error(def.where, "'" + id + "' is a definition, not a node",
                "reference it as <SubTree ID=\"" + id + "\"/>");
    return;
  }
  auto candidates = registry_.ids();
  for (const auto& d : definitionIds()) candidates.push_back(d);
  for (const auto& d : nodeCompilerIds()) candidates.push_back(d);
  diag_.error(def.where, "unknown node '" + id + "'", didYouMean(id, candidates));
}

// Below an element of unknown kind, everything is checked as anywhere else, so that one typo
// does not hide the errors under it (issue #2): its children, and its own pre/post-condition
// scripts, which do not depend on its kind. Its child count and ports depend on the kind and
// are not guessed at. The specs made here belong to a build that fails.
namespace {
// Where the scripts of an element of unknown kind are compiled to: a build that has one fails,
// so it is never instantiated. Its own type, not a KindSpec: a second makeSpec<KindSpec> call
// kept GCC from inlining the first into compileNode (+2% instructions for a 10,000-node build).
struct UnknownKindSpec final : NodeSpec {
  std::unique_ptr<Behavior> create(const Instantiator&) const override { return nullptr; }
};
}  // namespace

void Builder::checkBelowUnknown(const NodeDef& def, std::string_view path) {
  auto* placeholder = makeSpec<UnknownKindSpec>(def, def.tag, path);
  hooks(def, *placeholder);
  const ChildPaths paths(path, def.children);
  for (std::size_t i = 0; i < def.children.size(); ++i) compileNode(def.children[i], paths[i]);
}

}  // namespace libero
