#pragma once
// Each subcommand registers its options on the app and returns the exit code it will give.
// Exit codes: 0 done, 2 bad input, 3 no path, 4 search limit reached, 1 other failures.
// `compare` follows idiff instead: 0 PASS, 1 WARNING, 2 FAILURE (bad input included).

#include <functional>

namespace CLI {
class App;
}

namespace liondance::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNoPath = 3;
inline constexpr int kExitGaveUp = 4;

// Registers the subcommand; the returned function runs it once the command line is parsed.
using Runner = std::function<int()>;
Runner add_plan_command(CLI::App& app);
Runner add_piles_command(CLI::App& app);
Runner add_version_command(CLI::App& app);
Runner add_render_gltf_command(CLI::App& app);
Runner add_assets_command(CLI::App& app);
Runner add_animate_command(CLI::App& app);
Runner add_compare_command(CLI::App& app);
Runner add_render_command(CLI::App& app);
Runner add_farm_command(CLI::App& app);
Runner add_performers_command(CLI::App& app);

}  // namespace liondance::cli
