#pragma once
// Exit statuses of every gyropanel command, the contract other tools rely on. A header of its
// own so that the window and the renderer can return them without the command-line parser.
namespace gyropanel::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;  // a bad or unreadable input file (explained on stderr)
inline constexpr int kExitUsage = 2;     // a usage error, or no display for the window

}  // namespace gyropanel::cli
