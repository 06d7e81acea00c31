#pragma once
// The rules between keys: what no key of the parameter table can say alone (walls as thick as
// the kernel's support, a region inside the box, a window around its static angle, a case that
// fits the memory). The loader checks them in this order once every key is read (case_file.h);
// `droplab keys` lists them after the keys (cases/README.md). Adding a rule is one entry in
// key_rules.cpp.
#include <functional>
#include <string>
#include <vector>

#include "app/case/parameter_table.h"

namespace droplab {

// What a rule may ask of the file it checks.
class RuleContext {
 public:
  virtual ~RuleContext() = default;
  // Whether the file (or a --set) gives a value at this TOML path ("diagnostics.level",
  // "fill[1].radius").
  virtual bool Written(const std::string& path) const = 0;
  // Refuses the case: the message names the file and the line of `at` (of the nearest table
  // around it when it is not written, or the --set that gave it), then `key` (unless empty)
  // and `what`.
  [[noreturn]] virtual void Fail(const std::string& at, const std::string& key,
                                 const std::string& what) const = 0;
};

struct KeyRule {
  std::string keys;  // the keys it relates, as the table lists them
  std::string text;  // the rule, as the table says it
  // Refuses a case that breaks it; may fill in what follows from other keys (a default, a
  // wall's window from the surface's).
  std::function<void(Case&, const RuleContext&)> check;
};

const std::vector<KeyRule>& KeyRules();
// The rules as a Markdown table.
std::string KeyRulesMarkdown();

}  // namespace droplab
