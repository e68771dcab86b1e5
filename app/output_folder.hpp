// The output folder of `mrtsltp run`, checked before anything is simulated (docs/cli.md): an
// empty name, a file, or a place where nothing can be created or written is bad usage (exit 2,
// naming --output), not a failure found after the whole simulation.
#pragma once

#include <string>
#include <vector>

namespace mrtsltp::app {

// Creates `folder` (and its parents) if needed and proves it writable by creating and removing a
// file in it; `subfolders` (the runs of a suite) must not exist as anything but folders. Throws
// UsageError "WHERE: ...", WHERE naming the option or argument that gave the folder.
void prepare_output_folder(const std::string& folder, const std::vector<std::string>& subfolders,
                           const std::string& where = "--output");

}  // namespace mrtsltp::app
