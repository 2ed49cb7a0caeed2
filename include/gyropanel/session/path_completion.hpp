#pragma once
// Tab completion of a typed file path, for the File > Open box.
#include <string>
#include <vector>

namespace gyropanel::session {

struct Completion {
  std::string completed;                // the text extended by the longest common prefix
  std::vector<std::string> candidates;  // every match (file names, directories end in '/')
};

// Completes the last path component of typed against the directory's entries. Directories
// and the files whose names end in one of `extensions` (case-insensitively, each with its dot:
// ".csv") are offered; "~/" means $HOME.
Completion complete_path(const std::string& typed, const std::vector<std::string>& extensions = {".csv"});

}  // namespace gyropanel::session
