// apps/palpebra/progress_bar.hpp: a progress bar with ETA for long renders (stderr).
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace palpebra::cli {

class ProgressBar {
 public:
  // `total` steps; draws to `out` (std::cerr by default) at most every 100 ms.
  ProgressBar(long total, std::string label, std::ostream* out = nullptr);
  // Reports that `done` steps are complete.
  void update(long done);
  // Draws the final state and a newline.
  void finish();
  // "label [#####.....]  42/100  12.0 fps  ETA 0:05" for done steps after `elapsed_s`.
  static std::string format(const std::string& label, long done, long total, double elapsed_s, int width = 30);

 private:
  long total_;
  std::string label_;
  std::ostream* out_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
  bool interactive_ = false;
  long last_decile_ = 0;
  long done_ = 0;
};

}  // namespace palpebra::cli
