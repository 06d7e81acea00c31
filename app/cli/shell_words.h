#pragma once
// Words for the job script `droplab sweep --slurm` writes: a word quoted so that bash reads it
// back as it was, whatever it holds, and what a Slurm directive line cannot carry.
#include <optional>
#include <string>

namespace droplab {

// `word` in single quotes, each ' in it written as '\'' (POSIX shell quoting): bash reads it
// as one word, the same bytes, with no expansion of $, `, \, ; or a newline inside it.
std::string ShellQuote(const std::string& word);

// Why `value` cannot go on an `#SBATCH --option=value` line, or nothing when it can: Slurm
// splits such a line at blanks and reads quotes and backslashes in it, `%` starts one of its
// file-name patterns, and a newline would end the comment, making the rest a shell command.
std::optional<std::string> SlurmDirectiveProblem(const std::string& value);

}  // namespace droplab
