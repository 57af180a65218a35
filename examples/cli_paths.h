// Where the command line's files are: the bundled scenes, found relative to the program (an
// install puts them in <prefix>/share/plumbago/scenes beside <prefix>/bin/plumbago; the build
// tree stages them the same way), and output paths made ready before any work starts.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace plbcli {

// A wrong argument found after parsing (an output format that cannot hold what was asked, a
// missing input, a value the scene has no use for): exit 2 with the subcommand's usage, like
// CLI11's own errors. what() is "OPTION: message".
struct UsageError : std::runtime_error {
  UsageError(const std::string& option, const std::string& message) : std::runtime_error(option + ": " + message) {}
};

// The bundled scenes' folder, or "" when there is none where the program expects it.
std::string bundled_scenes_dir();
// The names of the bundled scenes (church, desk, ...), sorted; empty without the folder.
std::vector<std::string> bundled_scene_names();
// A scene argument: a path that exists is kept; a bare name is a bundled scene ("church": its
// church.json, "church.obj": that file). A path with a folder that does not exist, or a bare
// name that is neither, throws UsageError (naming `option`; the latter lists the bundled scenes).
std::string resolve_scene(const std::string& arg, const std::string& option);
// Makes the folders of an output file as needed and checks that the file can be written there,
// so a bad path fails at once, before any work; throws std::runtime_error naming `what` and the
// path. "" (no output) and "-" (stdout) are left alone.
void prepare_output(const std::string& path, const std::string& what);
// The same for an output folder: made with its parents, and checked writable.
void prepare_folder(const std::string& dir, const std::string& what);

}  // namespace plbcli
