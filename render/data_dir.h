// Where polywall's installed data lives (the fonts configuration, the paper scenarios), found from the
// binary that holds this code: the polywall executable, the Python module or a test. Nothing is looked up
// relative to the current folder or the source tree, so an installed polywall runs from any folder.
#pragma once

#include <filesystem>

namespace polywall::render {

// The nearest <ancestor>/share/polywall above the loaded binary that holds fonts.conf: PREFIX/share/polywall
// for PREFIX/bin/polywall and PREFIX/lib/python3/dist-packages/polywall*.so alike, and build/share/polywall
// (which the build fills the same way) for everything built in build/. Throws RenderError when none does.
const std::filesystem::path& data_dir();

}  // namespace polywall::render
