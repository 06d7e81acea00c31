#include "app/cli/shell_words.h"

namespace droplab {

std::string ShellQuote(const std::string& word) {
  std::string q = "'";
  for (const char c : word) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

std::optional<std::string> SlurmDirectiveProblem(const std::string& value) {
  for (const char c : value) {
    switch (c) {
      case ' ':
      case '\t':
      case '\v':
      case '\f':
        return "a blank (Slurm splits its directive lines at blanks)";
      case '\n':
      case '\r':
        return "a line break (it would end the #SBATCH comment)";
      case '\'':
      case '"':
      case '\\':
        return std::string("the character ") + c +
               " (Slurm reads quotes and backslashes in its "
               "directive lines)";
      case '%':
        return "a % (Slurm reads %a, %j and the like in a file name as patterns)";
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "a control character";
        break;
    }
  }
  return std::nullopt;
}

}  // namespace droplab
