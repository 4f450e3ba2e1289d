// palpebra/io/data_dir.hpp: where palpebra's shipped data (its heads) is found.
//
// The heads folder is, in this order:
//   1. $PALPEBRA_DATA_DIR/heads when the environment variable PALPEBRA_DATA_DIR is
//      set (it overrides: nothing else is tried);
//   2. <folder of the running executable>/../share/palpebra/heads: the installed
//      tree (bin/ and share/palpebra/heads/), and the build tree, where the build
//      copies assets/heads to build/<preset>/share/palpebra/heads;
//   3. the source tree's assets/heads, as a last resort (the checkout this
//      library was built from).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "palpebra/error.hpp"

namespace palpebra::io {

// The candidate heads folders in the order above (only the first when
// PALPEBRA_DATA_DIR is set).
std::vector<std::filesystem::path> heads_dir_candidates();

// The first candidate folder that holds `file_name`, joined with it; else an
// error naming the file and every folder looked in, and PALPEBRA_DATA_DIR.
Result<std::filesystem::path> find_shipped_head(const std::string& file_name);

}  // namespace palpebra::io
