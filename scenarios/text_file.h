#pragma once
// Whole text files in and out, for the harness's own files (scenario and sweep YAML, sweep
// tables and point files).
#include <string>

namespace regolith::scenarios {

/// The whole file; throws ScenarioError "path: cannot open <what> (reason)".
std::string ReadTextFile(const std::string& path, const std::string& what);
/// Writes `text` to `path` unless the file already holds exactly that text (then its
/// modification time stays, which sweep resume relies on); throws naming the file on failure.
void WriteTextFile(const std::string& path, const std::string& text);

}  // namespace regolith::scenarios
