#pragma once
// Every key a case file may hold, declared once: the loader checks files against this table,
// and `droplab keys` prints it as the reference in cases/README.md.
#include <string>
#include <vector>

namespace droplab {

enum class KeyType { kNumber, kInteger, kBool, kString };

struct KeySpec {
  std::string path;  // dotted; "[]" marks an element of an array of tables
  KeyType type;
  std::string unit;
  std::string default_text;  // "required", or the value used when the key is left out
  std::string description;
};

const std::vector<KeySpec>& CaseKeys();
// The table as Markdown.
std::string CaseKeysMarkdown();

}  // namespace droplab
