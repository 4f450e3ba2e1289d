// The CLI's TaskRunner (palpebra/lids/morph_basis.hpp): tasks spread over the
// machine's cores with TBB. Each task writes only its own outputs, so results
// do not depend on how many threads run them.
#pragma once

#include <cstddef>
#include <functional>

namespace palpebra::cli {

// Runs task(0), ..., task(n - 1) on TBB's worker threads and returns when all
// are done; one task at a time per thread.
void run_parallel_tasks(size_t n, const std::function<void(size_t)>& task);

}  // namespace palpebra::cli
