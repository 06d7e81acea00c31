// The job script's quoting: any word, quoted, reads back as itself under the POSIX shell's rules
// for single quotes and backslashes, with nothing outside them a shell could expand; and the
// #SBATCH check answers every value without a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/cli/shell_words.h"

namespace {

// The word a POSIX shell reads from `q`, which may hold only '...' runs and \-escaped characters:
// any other character outside quotes is a defect of ShellQuote.
std::string Unquote(const std::string& q) {
  std::string word;
  for (size_t k = 0; k < q.size(); ++k) {
    if (q[k] == '\'') {
      const size_t end = q.find('\'', k + 1);
      if (end == std::string::npos) __builtin_trap();  // an unterminated quote
      word.append(q, k + 1, end - k - 1);
      k = end;
    } else if (q[k] == '\\' && k + 1 < q.size()) {
      word += q[++k];
    } else {
      __builtin_trap();  // a character the shell would read as syntax or expand
    }
  }
  return word;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string word(reinterpret_cast<const char*>(data), size);
  if (Unquote(droplab::ShellQuote(word)) != word) __builtin_trap();
  (void)droplab::SlurmDirectiveProblem(word);
  return 0;
}
