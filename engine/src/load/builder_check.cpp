// The check of `libero check` (docs/cli.md): the main behaviour as a run builds it, then every
// other definition of the files named, so that none goes unchecked because nothing calls it yet.
#include "load/builder_impl.hpp"

#include <algorithm>
#include <string_view>

namespace libero {

namespace {

// The IDs of the <SubTree ID="..."> elements anywhere below `def`, as written: which definitions
// another one calls, known before anything is compiled.
void collectCalls(const NodeDef& def, std::unordered_set<std::string_view>& calls) {
  for (const NodeDef& c : def.children) {
    if (c.tag == "SubTree")
      if (const AttributeDef* id = c.attribute("ID")) calls.insert(id->value);
    collectCalls(c, calls);
  }
}

// The nodes of a compiled behaviour, subtrees expanded: the size of its Program::nodes().
std::size_t countNodes(const NodeSpec* root) {
  std::size_t n = 0;
  std::vector<const NodeSpec*> stack{root};
  while (!stack.empty()) {
    const NodeSpec* s = stack.back();
    stack.pop_back();
    ++n;
    stack.insert(stack.end(), s->children().begin(), s->children().end());
  }
  return n;
}

}  // namespace

// As if called by <SubTree ID="id" _autoremap="true"/> from a scope of its own: every key and
// argument the definition takes from its caller comes from that scope, so that no port or
// argument is missing (there is no caller to blame) and its keys clash with no other
// definition's, as they would not where it is called.
void Builder::compileAlone(const std::string& id, const NodeDef& def) {
  const NodeDef callSite{
      "SubTree", def.where, {{"ID", id, def.where}, {"_autoremap", "true", def.where}}, {}};
  pushScope(id, {}, false);
  specsBefore_ = data_->specs.size();  // the node limit is each definition's, checked alone
  compileReference(id, callSite, id);
  popScope();
}

CheckSummary Builder::check(const std::vector<Document>& docs,
                            const std::vector<std::string>& files, const std::string& mainName) {
  addDocuments(docs);
  CheckSummary summary;
  // A main that is misnamed is reported, and the definitions are checked all the same.
  if (std::string main; chooseMain(docs, mainName, true, main) && !main.empty()) {
    summary.main = main;
    data_->mainId = main;
    data_->root = compileReference(main, *definition(main), main);
  }
  // The named files' definitions, not their includes': an included library is checked as far as
  // these use it, and whole when it is named itself (not once more for every file using it).
  std::vector<std::pair<const std::string*, const NodeDef*>> own;
  std::unordered_set<std::string_view> called;
  for (const auto& doc : docs) {
    if (std::find(files.begin(), files.end(), doc.path) == files.end()) continue;
    for (const auto& def : doc.definitions) {
      const AttributeDef* id = def.attribute("ID");
      if (!id || definition(id->value) != &def) continue;  // addDocuments reported it
      own.emplace_back(&id->value, &def);
      collectCalls(def, called);
    }
  }
  // Those nothing calls first: a definition that another one calls is checked there, with its
  // caller's ports, and not a second time alone. Then whatever is left (a cycle of definitions
  // that nothing else calls, or one whose caller did not compile).
  for (const bool calledToo : {false, true})
    for (const auto& [id, def] : own)
      if (!reached_.count(def) && (calledToo || !called.count(*id))) compileAlone(*id, *def);
  finish();
  if (data_->root) summary.mainNodes = countNodes(data_->root);
  summary.definitions = reached_.size();
  return summary;
}

CheckSummary checkDefinitions(const Registry& registry, BlackboardSchema& schema,
                              ParamTable& params, const std::vector<Document>& documents,
                              const std::vector<std::string>& files, const std::string& main,
                              Diagnostics& diag) {
  Diagnostics local;
  Builder builder(registry, schema, params, local);
  CheckSummary summary = builder.check(documents, files, main);
  diag.appendOnce(local);
  return summary;
}

}  // namespace libero
