#pragma once
// Text that reaches a shell or sbatch: every name and path goes into generated scripts
// single-quoted, so a shot or folder called `a'; rm -rf x; '` is only ever a name; a name in a
// comment goes through comment_text, so a newline in it cannot start a command.

#include <string>
#include <string_view>
#include <vector>

namespace liondance::farm {

// 'text' with each ' written as '\'' (POSIX sh, bash): the shell reads back exactly `text`.
std::string shell_quote(std::string_view text);

// `text` made safe for the rest of a `#` comment line (bash and sbatch end a comment only at a
// newline): every control character written as an escape ("\n", "\r", "\t", "\x1b"), and
// each backslash doubled so that the escapes read back unambiguously.
std::string comment_text(std::string_view text);

// The words quoted and joined by spaces: a command line to paste into a shell.
std::string shell_command(const std::vector<std::string>& argv);

// A Slurm job name from any text: letters, digits, '.', '_' and '-' kept, others become '_'
// (at most 64 characters).
std::string job_name(std::string_view text);

// A folder for sbatch --output, where "%" starts a replacement symbol: each "%" doubled (add
// the file name with its %A, %a, %j after).
std::string slurm_filename(std::string_view path);

// True when `text` needs no quoting anywhere: only letters, digits and "/._+-=:,@%".
bool plain_word(std::string_view text);

}  // namespace liondance::farm
